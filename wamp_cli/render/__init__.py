"""Pictures of instances and plans, in the manner of Figure 1a of Kiesel et al. (2012).

The cost field is a heat map (white is cheap, red is dear), keep-outs are grey triangles,
waypoints are circles with their ids and allowed-heading wedges, vehicle starts are triangles
pointing along their headings. A plan adds each vehicle's flown path in its own colour, its
visits as "id @ time" labels, the unassigned waypoints as dashed red circles, and a title with
status, cost, makespan and objective.

Drawing uses `matplotlib.figure.Figure` directly (the Agg and SVG renderers, no pyplot), so no
global figure state builds up, and files are written atomically.
"""


from .figure import FORMATS, render

__all__ = ["FORMATS", "render"]
