"""Reachability analysis of phaseguard's braking laws (issue 4).

- ``model``: the closed-loop system model (1 kHz phase + limiter, robot tracking with lag and
  Panda limits, sensing rate/latency/error, bounded human motion) and ISO constants.
- ``cases``: the laws, the paper's parameter sets and the scenario geometries.
- ``human``: the human motion parametrisation shared by the optimiser and the re-simulation.
- ``resim``: the re-simulation of a trajectory through the compiled kernel (the true values).
- ``surrogate``: the same closed loop in CasADi (laws from analysis/casadi_laws.py) with the
  non-smooth pieces relaxed, for the optimiser only.
- ``falsify``: the structured falsifier grid (head-on, oblique, side and behind-side entries;
  contacts at the horizon's end and, where the path is faster earlier, at earlier times) run
  through the kernel; its best candidates seed ipopt.
- ``search``: worst-case NLPs (multiple shooting, ipopt from the falsifier's seeds).
- ``bounds``: closed-form bounds; ``synthesis``: smallest safe parameters; ``plots``; ``run``.
"""
