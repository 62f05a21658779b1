"""Arenas: YAML task spec -> PyBullet world -> gymnasium env with labels, cost and RM.

`spec` (loading, validation; light), `geometry` (analytic distances and rays), `world`
(PyBullet bodies), `env` (the plain `ArenaEnv`), `wrappers` (the reward machine and shaping),
`render` (top-down PIL drawing). Import the submodules you need; this package imports nothing.
"""
