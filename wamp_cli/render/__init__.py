"""Pictures of instances and plans, in the manner of Figure 1a of Kiesel et al. (2012).

The cost field is a heat map (white is cheap, red is dear), keep-outs are grey triangles,
waypoints are circles with their ids and allowed-heading wedges, vehicle starts are triangles
pointing along their headings. The constraints are drawn too (`constraints`): windows, pins and
forbidden vehicles as a small label under each waypoint (fewer on crowded maps), a pin as a
ring in its vehicle's colour, relative constraints as dashed arrows with their bounds. A plan
adds each vehicle's flown path in its own colour, its visits as "id @ time" labels, the
unassigned waypoints as dashed red circles, a title with status, cost, makespan and objective,
and below the map a timeline (`timeline`): a row per vehicle, each visit a dot on its window.

Drawing uses `matplotlib.figure.Figure` directly (the Agg and SVG renderers, no pyplot), so no
global figure state builds up, and files are written atomically.
"""


from .figure import FORMATS, render

__all__ = ["FORMATS", "render"]
