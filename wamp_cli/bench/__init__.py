"""`wamp bench`: solve and validate every instance of a folder, in parallel, and summarise.

Paper, "Scaling Behavior" (Figure 3): each glyph is the mean time and cost over a group of
instances, with 95% confidence intervals on both means (the paper joins the groups in order of
size; here groups are separate markers, see "Plot"). This module produces those numbers, the
tables, a results file and the picture.

Choices where the contract is silent:

- **Which files.** `collect_instances` walks the folder and its subfolders (not following
  symbolic links, skipping hidden files and folders) for `*.yaml`, `*.yml` and `*.json`.
  Plan files are skipped: any `*.plan.json`, and any JSON file whose top level has a `format`
  key (plans, and the bench's own JSON results, which carry `"format": "wamp-bench/1"`).
  A file that cannot be read or parsed is *not* skipped: it becomes an error row, so a typo in
  an instance is reported rather than silently ignored. Order is natural order of the relative
  path (`wp10-v4-s2` before `wp10-v4-s10`).
- **Groups.** An instance in a subfolder belongs to the group named by that subfolder's path
  relative to the benched folder (`sets/wp10/a.yaml` benched from `sets` is group `wp10`).
  An instance at the top level is grouped by its file name less a trailing seed suffix
  `-s<digits>` (or `_s<digits>`, `-seed<digits>`): `wp10-v4-s3.yaml` is group `wp10-v4`,
  `application-s0.yaml` is `application`; a name without that suffix is a group of its own.
- **Rows.** One per instance and surrogate, in instance order and then the order of
  `BenchParams.surrogates`, whatever order the workers finish in, so `--jobs` changes only
  the timings. `seconds` is the wall time of the solve call alone (not reading, not
  validating); the stage columns are the planner's own `stats.stages.*.seconds` (NaN when the
  plan has none). With `jobs > 1` the solves share the machine, so timings are only comparable
  between runs with the same `jobs`.
- **Validity.** A plan is checked as `wamp solve` would write it: serialised to JSON, read
  back, then `validate_plan`, plus a check that it embeds the benched instance
  (`instance_difference`). `valid` is true when there is no violation; `status` is the plan's
  (`complete`, `partial`, `infeasible`), or `error` when reading the instance or solving raised
  (any exception, `WampError` or not; the message is in `error`). One failure never stops the
  bench.
- **Summaries** per (group, surrogate). Time statistics use every row that produced a plan;
  cost and objective statistics use only valid, complete plans (a partial plan's cost is not
  comparable: it skipped waypoints). Each mean has a 95% confidence half-width from Student's
  t, `t(0.975, n-1) * s / sqrt(n)` with the sample standard deviation; with n = 1 the
  half-width is NaN (one sample says nothing about spread: tables show `-`, the plot draws no
  bar), with n = 0 the mean is NaN too. Summaries are ordered by group family (the group name
  with its digit runs replaced, `wp*-v*`), then size (mean waypoints, then vehicles), then name.
- **Exit code.** `bench_exit_code` is 0 only when there is at least one row and every row is
  a valid plan: a valid partial plan counts as valid (the contract: "0 when every plan is
  valid"); the tables show how many were complete.
- **Results file.** `.csv`: the rows, one per line, columns in `BenchRow` field order, NaN and
  missing values empty, booleans `true`/`false`. `.json`: `{"format": "wamp-bench/1", "rows":
  [...], "groups": [...]}` with NaN as `null`. Anything else is a `UsageError` naming `--out`
  (`--plot` for a picture other than `.png` or `.svg`), before any solve. Written
  atomically.
- **Plot.** One panel per group family with at least two groups (so a folder holding both of
  the paper's scaling sets gives its left and centre plots), plus one panel for all the other
  groups; in each, one glyph and colour per surrogate at (mean time, mean cost) with 95%
  error bars both ways, and each group's name next to its first glyph; the time axis starts
  at 0. No line joins two groups: they hold different instances, and a line would suggest a
  trend between unrelated points. A faint grey line joins the glyphs of one group across
  surrogates (the same instances, solved another way). `.png` or `.svg`, drawn without
  pyplot, written atomically. Groups without a valid complete plan have no glyph.
"""


from .discover import INSTANCE_SUFFIXES, collect_instances, family_of, group_of, natural_key
from .plot import bench_figure, plot_results
from .results import RESULTS_FORMAT, check_outputs, write_results
from .rows import STAGES, BenchRow, GroupSummary
from .run import BenchParams, run_bench
from .summary import bench_exit_code, mean_ci, summarize
from .table import format_number, print_table

__all__ = [
    "INSTANCE_SUFFIXES",
    "RESULTS_FORMAT",
    "STAGES",
    "BenchParams",
    "BenchRow",
    "GroupSummary",
    "bench_exit_code",
    "bench_figure",
    "check_outputs",
    "collect_instances",
    "family_of",
    "format_number",
    "group_of",
    "mean_ci",
    "natural_key",
    "plot_results",
    "print_table",
    "run_bench",
    "summarize",
    "write_results",
]
