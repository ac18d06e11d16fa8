"""The second core: forked helpers (`fork`) and the planner's routing on them (`speculation`).

Nothing here changes a result, only how soon it is ready (docs/design.md, "The second core").
"""
