"""Worst-case search: CasADi NLPs (multiple shooting, ipopt, several starts) over the human's
motion, the sensing error and the scenario geometry, each result re-simulated through the kernel.

Objectives (the human keypoint is a ball of radius ``model.human_radius``; d = surface distance):

- ``static``: the human stands still (the paper's setting); minimise the separation d(T) at the
  end of a long horizon (the robot has come to rest, or creeps: flagged).
- ``moving``: the human moves (|v| <= v_h, |a| <= a_h) and stands still for the last
  ``model.settle`` s, while the robot is still moving when the human stops
  (Omega_star >= 5 % Omega); minimise d(T): how close does the robot come to rest?
- ``contact``: the human moves and touches the robot at a contact node t_c (d(t_c) <= 0);
  maximise the robot's reference speed there (the kernel's value: speed at the first contact).
  t_c is the node nearest to the kernel's first contact of the falsifier candidate that seeds
  the run (the end of the horizon, or earlier: on the cosine path the nominal speed is highest
  near the start, so an early contact is faster than one at T). The NLP of contact node n_c
  (one solver per node, cached) has the shooting constraints of nodes 1..n_c only; the node
  states after it and the human's accelerations on segments that start after it do not enter
  it and are held at the seed's values (fixed by their bounds).

The robot starts in steady motion with the human outside every zone (d(0) >= d_start). Each
problem runs in three stages: the structured falsifier grid of analysis/reach/falsify.py through
the kernel; ipopt seeded by its best candidates (distinct approach angles first; reach-full adds
random starts); the re-simulation of every ipopt point. The optimiser runs the surrogate of
analysis/reach/surrogate.py on a coarser grid (``dt_opt``); the reported value is the kernel's
(analysis/reach/resim.py), the worst over everything evaluated, with its source: the falsifier,
a converged ipopt point (a local optimum of the surrogate) or a non-converged one (only a
falsification witness). Every value is found by search: a lower bound on the worst case.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from analysis.reach import cases as cs
from analysis.reach import falsify, resim
from analysis.reach.human import Motion, frame_time
from analysis.reach.model import SystemModel
from analysis.reach.surrogate import interval_function, tick_function

OBJECTIVES = ("static", "moving", "contact")
CONVERGED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


@dataclass(frozen=True)
class Settings:
    dt_opt: float = 0.005      # [s] optimiser grid
    nodes: int = 30            # shooting intervals
    segments: int = 12         # human acceleration segments
    horizon_static: float = 8.0
    horizon_moving: float = 2.4
    horizon_contact: float = 1.6
    starts: int = 2            # ipopt runs seeded by the falsifier's best (distinct angles)
    random_starts: int = 0     # further ipopt runs from random guesses (seeded)
    full_grid: bool = False    # the falsifier's finer grid (reach-full)
    max_iter: int = 100
    max_cpu: float = 5.0       # [s] per ipopt run

    def horizon(self, objective: str) -> float:
        return {"static": self.horizon_static, "moving": self.horizon_moving,
                "contact": self.horizon_contact}[objective]


# the default run's settings (`make reach`): the optimiser on a 10 ms grid, one ipopt run seeded by
# the falsifier's best candidate; reach-full refines the grid and adds seeds (analysis/reach/run.py)
DEFAULT = Settings(dt_opt=0.01, nodes=20, starts=1, horizon_static=5.0)


def d_start(cfg: Any, sc: cs.Scenario, model: SystemModel) -> float:
    """A start distance at which every law in use gives gamma = 0 [m] (surface distance)."""
    v = sc.speed()
    law = cfg.law.name.lower()
    pad = model.sensing_error + 0.05
    reach = [cfg.rsz_radius] if law == "rsz" else []
    if law == "fused" and cfg.beta_io > 0:
        reach.append(2.0 * cfg.kappa_out * v)
    if law == "fused" and cfg.beta_pw > 0:
        reach.append(cfg.r_out_h + cfg.window_delta * sc.path.dpos_max)
    if law == "ssm" or (law == "fused" and cfg.ssm_floor):
        vh = max(cfg.ssm_human_speed, model.human_speed)
        a, tr = cfg.ssm_deceleration, cfg.ssm_reaction_time
        reach.append(vh * (tr + v / a) + v * tr + v * v / (2 * a) + cfg.ssm_intrusion
                     + cfg.ssm_robot_uncertainty + cfg.sensor_uncertainty)
    return max(reach + [0.0]) + pad


@dataclass
class Problem:
    law: str
    pset: str
    scenario: str
    objective: str
    model: SystemModel
    settings: Settings = field(default_factory=Settings)

    def __post_init__(self) -> None:
        self.sc = cs.SCENARIOS[self.scenario]
        self.cfg = cs.make_config(self.law, self.pset, self.sc.omega())
        self.T = self.settings.horizon(self.objective)
        st = self.settings
        self.M = max(1, int(round(self.T / (st.nodes * st.dt_opt))))
        self.N = st.nodes
        self.dt = self.T / (self.N * self.M)
        self.nh = 0 if self.objective == "static" else st.segments
        self.t_move = self.T - (self.model.settle if self.objective == "moving" else 0.0)
        self.seg = self.t_move / self.nh if self.nh else 1.0
        self.dstart = d_start(self.cfg, self.sc, self.model)
        om, lag = self.cfg.omega, self.model.robot_lag
        x, y = self.sc.path.pos(self.sc.phi0 - om * lag)
        self.s0 = np.array([self.sc.phi0, om, 0.0, float(x), float(y)])

    # ---- decision vector: x0 (2), err (2), acc (2 nh), S_1..S_N (5 N) -----------------------
    def split(self, w: Any) -> tuple[Any, Any, list[tuple[Any, Any]], Any]:
        x0, err = w[0:2], w[2:4]
        acc = [(w[4 + 2 * i], w[5 + 2 * i]) for i in range(self.nh)]
        k = 4 + 2 * self.nh
        S = ca.reshape(w[k:k + 5 * self.N], 5, self.N) if isinstance(w, (ca.MX, ca.SX)) \
            else np.reshape(w[k:k + 5 * self.N], (self.N, 5)).T
        return x0, err, acc, S

    def motion(self, x0: Any, acc: list[tuple[Any, Any]]) -> Motion:
        return Motion((x0[0], x0[1]), tuple(acc), self.seg)

    def sensed(self, mo: Motion, err: Any) -> tuple[list[Any], list[Any]]:
        """Sensed positions per optimiser tick and true positions at the nodes."""
        knots = mo.knots()
        rate, lat = self.model.sensing_rate, self.model.sensing_latency
        H = []
        for i in range(self.N * self.M):
            hx, hy = mo.at(frame_time(i * self.dt, rate, lat), knots)
            H.append((hx + err[0], hy + err[1]))
        nodes = [mo.at(k * self.M * self.dt, knots) for k in range(self.N + 1)]
        return H, nodes

    def _common(self) -> None:
        """The pieces every NLP of the problem shares: the human's sensed and true positions as a
        function of the decision vector, the surrogate's tick and interval functions."""
        if hasattr(self, "hfun"):
            return
        nw = 4 + 2 * self.nh + 5 * self.N
        w = ca.SX.sym("w", nw)
        x0, err, acc, _ = self.split(w)
        mo = self.motion(x0, acc)
        H, nodes = self.sensed(mo, err)
        self.hfun = ca.Function("hum", [w], [ca.horzcat(*[ca.vertcat(*h) for h in H]),
                                             ca.horzcat(*[ca.vertcat(*q) for q in nodes])])
        if self.nh:
            _, vs = mo.knots()
            self.vfun = ca.Function("v", [w], [ca.vertcat(*[ca.vertcat(*v) for v in vs])])
        self.tick = tick_function(self.cfg, self.sc, self.model, self.dt)
        self.F1 = interval_function(self.tick, self.M)
        self._nlps: dict[int, dict[str, Any]] = {}

    def build(self, n_c: int | None = None) -> None:
        """The NLP of contact node n_c (default and other objectives: the last node): variables,
        bounds, constraints, objective, one ipopt solver (cached per node); sets self.solver,
        self.solver_g, self.lbx/ubx/lbg/ubg, self.fixed, self.n_c."""
        self._common()
        n_c = self.N if n_c is None else min(max(int(n_c), 1), self.N)
        if n_c not in self._nlps:
            self._nlps[n_c] = self._build(n_c)
        for key, val in self._nlps[n_c].items():
            setattr(self, key, val)

    def _build(self, n_c: int) -> dict[str, Any]:
        nw = 4 + 2 * self.nh + 5 * self.N
        F = interval_function(self.tick, self.M).map(n_c)
        W = ca.MX.sym("w", nw)
        Hm, Nm = self.hfun(W)
        _, _, _, S = self.split(W)
        S_prev = ca.horzcat(ca.DM(self.s0), S[:, :n_c - 1])
        S_next = F(S_prev, Hm[:, :n_c * self.M])
        rho = self.model.human_radius

        def dist(k: int) -> Any:
            s = self.s0 if k == 0 else S[:, k - 1]
            e = ca.vertcat(s[3], s[4]) - Nm[:, k]
            return ca.sqrt(ca.dot(e, e) + 1e-12) - rho

        g = [ca.vec(S_next - S[:, :n_c])]
        lbg = [np.zeros(5 * n_c)]
        ubg = [np.zeros(5 * n_c)]
        g.append(ca.dot(W[2:4], W[2:4]))  # sensing error
        lbg.append([0.0])
        ubg.append([self.model.sensing_error ** 2])
        g.append(dist(0))  # start outside every zone
        lbg.append([self.dstart])
        ubg.append([np.inf])
        if self.nh:
            V = ca.reshape(self.vfun(W), 2, self.nh + 1)
            A = ca.reshape(W[4:4 + 2 * self.nh], 2, self.nh)
            g += [ca.sum1(V * V).T, ca.sum1(A * A).T]
            lbg += [np.zeros(self.nh + 1), np.zeros(self.nh)]
            ubg += [np.full(self.nh + 1, self.model.human_speed ** 2),
                    np.full(self.nh, self.model.human_acc ** 2)]
        om = self.cfg.omega
        if self.objective != "contact":
            # the human ends on the path (its ball meets the path line): a collision course
            g.append(Nm[1, -1] ** 2)
            lbg.append([0.0])
            ubg.append([rho ** 2])
        if self.objective == "moving":
            g.append(V[:, -1])  # at rest after t_move
            lbg.append([0.0, 0.0])
            ubg.append([0.0, 0.0])
            k_stop = int(round(self.t_move / (self.M * self.dt)))
            g.append(S[1, k_stop - 1])
            lbg.append([0.05 * om])
            ubg.append([np.inf])
        if self.objective == "contact":
            # touch at node n_c (the re-simulation takes the speed at the first contact)
            g.append(dist(n_c))
            lbg.append([-np.inf])
            ubg.append([0.0])
            dx, dy = self.sc.path.dpos(S[0, n_c - 1], ca)
            f = -S[1, n_c - 1] * ca.sqrt(dx * dx + dy * dy + 1e-12)
        else:
            f = dist(self.N)
        (bx, by) = self.sc.box
        lbx = np.full(nw, -np.inf)
        ubx = np.full(nw, np.inf)
        lbx[0:2], ubx[0:2] = (bx[0], by[0]), (bx[1], by[1])
        # held at the seed: node states after n_c, accelerations of segments starting after it
        t_c = n_c * self.M * self.dt
        fixed = [4 + 2 * i + j for i in range(self.nh) if i * self.seg >= t_c - 1e-9
                 for j in (0, 1)]
        k0 = 4 + 2 * self.nh
        fixed += list(range(k0 + 5 * n_c, nw))
        opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                "ipopt.max_iter": self.settings.max_iter,
                "ipopt.max_cpu_time": self.settings.max_cpu, "ipopt.tol": 1e-7,
                "ipopt.acceptable_tol": 1e-4}
        nlp = {"x": W, "f": f, "g": ca.vertcat(*g)}
        return {"solver": ca.nlpsol("worst", "ipopt", nlp, opts),
                "solver_g": ca.Function("g", [W], [nlp["g"]]),
                "lbx": lbx, "ubx": ubx, "fixed": np.array(fixed, dtype=int), "n_c": n_c,
                "lbg": np.concatenate([np.ravel(x) for x in lbg]),
                "ubg": np.concatenate([np.ravel(x) for x in ubg])}

    def contact_node(self, t_c: float | None) -> int:
        """The node nearest to the contact time t_c (None: the last node)."""
        if t_c is None:
            return self.N
        return min(max(int(round(t_c / (self.M * self.dt))), 1), self.N)

    # ---- starts --------------------------------------------------------------------------------
    def guess(self, x0: tuple[float, float], rng: np.random.Generator | None) -> np.ndarray:
        """A consistent initial point: human plan toward the robot's future position, sensing
        error pointing away from the robot, node states simulated forward."""
        mdl = self.model
        xr0 = self.s0[3:5]
        x0a = np.array(x0, dtype=float)
        d0 = np.linalg.norm(x0a - xr0) - mdl.human_radius
        if d0 < self.dstart:  # push the start out along the line from the robot
            u = (x0a - xr0) / max(np.linalg.norm(x0a - xr0), 1e-9)
            x0a = xr0 + u * (self.dstart + mdl.human_radius + 1e-3)
        lo = np.array([self.sc.box[0][0], self.sc.box[1][0]])
        hi = np.array([self.sc.box[0][1], self.sc.box[1][1]])
        x0a = np.clip(x0a, lo, hi)
        away = x0a - xr0
        err = mdl.sensing_error * 0.99 * away / max(np.linalg.norm(away), 1e-9)
        acc = self.plan(x0a, rng) if self.nh else np.zeros((0, 2))
        w = self.pack(x0a, err, acc)
        if self.objective == "contact":
            # contact: re-aim twice at where the (braking) robot actually is at T
            for _ in range(2):
                w = self.pack(x0a, err, self.plan(x0a, rng, goal=w[-5:][3:5]))
        return w

    def pack(self, x0: np.ndarray, err: np.ndarray, acc: np.ndarray) -> np.ndarray:
        """The decision vector of a human motion, with the node states simulated forward through
        the surrogate (a consistent multiple-shooting start)."""
        self._common()
        w = np.concatenate([np.asarray(x0, float), np.asarray(err, float),
                            np.asarray(acc, float).ravel(), np.zeros(5 * self.N)])
        Hm = np.array(self.hfun(w)[0])
        s = self.s0.copy()
        S = []
        for k in range(self.N):
            s = np.array(self.F1(s, Hm[:, k * self.M:(k + 1) * self.M])).ravel()
            S.append(s)
        w[4 + 2 * self.nh:] = np.concatenate(S)
        return w

    def plan(self, x0: np.ndarray, rng: np.random.Generator | None,
             goal: np.ndarray | None = None) -> np.ndarray:
        """Accelerations of a trapezoidal walk to a point of the path: the robot's nominal
        position at t_move plus a lead (moving: arrive at rest; contact: arrive at speed)."""
        sc, mdl = self.sc, self.model
        lead = 0.1 if rng is None else rng.uniform(0.0, 0.3)
        t_go = self.t_move
        x, y = sc.path.pos(sc.phi0 + self.cfg.omega * t_go)
        dx, dy = sc.path.dpos(sc.phi0 + self.cfg.omega * t_go)
        tang = np.array([float(dx), float(dy)])
        tang /= max(np.linalg.norm(tang), 1e-9)
        if goal is None:
            goal = np.array([float(x), float(y)]) + \
                (lead if self.objective == "moving" else 0.0) * tang
        u = goal - x0
        dist = float(np.linalg.norm(u))
        u /= max(dist, 1e-9)
        a = 0.9 * mdl.human_acc
        ramps = 2.0 if self.objective == "moving" else 1.0
        # cruise speed v: ramps * v^2 / (2 a) + v (t_go - ramps * v / a) = dist
        A = -ramps / (2.0 * a)
        disc = t_go * t_go + 4.0 * A * dist
        v = (-t_go + math.sqrt(disc)) / (2.0 * A) if disc >= 0 else 0.9 * mdl.human_speed
        v = min(max(v, 0.0), 0.9 * mdl.human_speed)
        n_acc = max(1, int(round(v / (a * self.seg))))
        a_eff = v / (n_acc * self.seg)
        acc = np.zeros((self.nh, 2))
        acc[:n_acc] = a_eff * u
        if self.objective == "moving":
            acc[self.nh - n_acc:] = -a_eff * u
        return acc

    def random_starts(self, seed: int) -> list[np.ndarray]:
        """Random guesses in the scenario's box (reach-full only), seeded."""
        rng = np.random.default_rng(seed)
        (bx, by) = self.sc.box
        return [self.guess((rng.uniform(*bx), rng.uniform(*by)), rng)
                for _ in range(self.settings.random_starts)]

    # ---- solve and re-simulate -----------------------------------------------------------------
    def resimulate(self, w: np.ndarray, record: bool = False) -> tuple[dict[str, Any], Any]:
        x0, err, acc, _ = self.split(w)
        mo = Motion((float(x0[0]), float(x0[1])),
                    tuple((float(a), float(b)) for a, b in acc), self.seg)
        traj = resim.simulate(self.cfg, self.sc, self.model, mo, (float(err[0]), float(err[1])),
                              horizon=self.T, record=record)
        m = traj.metrics()
        m["x0"] = [float(x0[0]), float(x0[1])]
        m["err"] = [float(err[0]), float(err[1])]
        m["acc"] = [[float(a), float(b)] for a, b in acc]
        m["seg"] = self.seg
        return m, traj

    def admissible(self, w: np.ndarray, tol: float = 1e-5) -> bool:
        """Does w respect the model (sensing error, human speed/acceleration, start distance,
        box, rest after t_move)? Infeasible ipopt exits are discarded (the current build)."""
        g = np.array(self.solver_g(w)).ravel() if hasattr(self, "solver_g") else None
        if g is None:
            return True
        k = 5 * self.n_c  # skip the shooting gaps: the re-simulation does not use the nodes
        scale = np.maximum(1.0, np.abs(self.lbg[k:]))
        ok_g = np.all(g[k:] >= self.lbg[k:] - tol * scale) and \
            np.all(g[k:] <= self.ubg[k:] + tol * np.maximum(1.0, np.abs(self.ubg[k:])))
        ok_x = np.all(w >= self.lbx - tol) and np.all(w <= self.ubx + tol)
        return bool(ok_g and ok_x)

    def true_value(self, m: dict[str, Any]) -> float:
        """The quantity the search worsens, from the kernel's trajectory (smaller is worse)."""
        if self.objective == "contact":
            return -m["speed_at_contact"]
        if m["d_rest"] == 0.0:
            return 0.0
        # at rest: the separation there; still moving at the end (it passed the human, or
        # creeps): the closest approach, if that is smaller
        return m["d_final"] if m["at_rest"] else min(m["d_final"], m["d_min"])

    def evaluate(self, x0: np.ndarray, err: np.ndarray, acc: np.ndarray
                 ) -> dict[str, Any] | None:
        """Kernel metrics of one falsifier candidate (None if it breaks the objective's premise:
        'moving' needs the robot still moving when the human stops)."""
        mo = Motion((float(x0[0]), float(x0[1])), tuple((float(a), float(b)) for a, b in acc),
                    self.seg)
        settle = self.model.worst_age + 2.0 * self.cfg.dt + \
            (self.t_move if self.objective == "moving" else 0.0)
        traj = resim.simulate(self.cfg, self.sc, self.model, mo, (float(err[0]), float(err[1])),
                              horizon=self.T, stop_at_contact=self.objective == "contact",
                              settle_after=None if self.objective == "contact" else settle)
        if self.objective == "moving":
            k = int(round(self.t_move / self.cfg.dt))
            if k < len(traj.omega) and traj.omega[k] < 0.05 * self.cfg.omega:
                return None
        m = traj.metrics()
        m["x0"] = [float(x0[0]), float(x0[1])]
        m["err"] = [float(err[0]), float(err[1])]
        m["acc"] = [[float(a), float(b)] for a, b in acc]
        m["seg"] = self.seg
        return m

    def seeds(self, evals: list[tuple[float, str, Any, float]]
              ) -> list[tuple[str, float, Any, float]]:
        """The ipopt seeds: the best falsifier candidates, the first ones of distinct approach
        angles (tag up to ' b='), then the next best."""
        order = sorted(range(len(evals)), key=lambda i: evals[i][0])
        first, used = [], set()
        for i in order:
            key = evals[i][1].split(" b=")[0]
            if key not in used:
                used.add(key)
                first.append(i)
        pick = first[: self.settings.starts]
        pick += [i for i in order if i not in pick][: self.settings.starts - len(pick)]
        out = [evals[i] for i in pick]
        return [(tag, value, cand, t_c) for value, tag, cand, t_c in out]

    def run(self, seed: int = 0) -> dict[str, Any]:
        """Falsifier grid through the kernel, then ipopt from its best candidates; every value
        reported is the kernel's (re-simulated), the best over everything evaluated."""
        t0 = time.perf_counter()
        pool: list[dict[str, Any]] = []
        evals = []
        for x0, err, acc, tag, t_aim in falsify.candidates(self, self.settings.full_grid):
            m = self.evaluate(x0, err, acc)
            if m is None:
                continue
            m["source"], m["tag"] = "falsifier", tag
            m["w"] = np.concatenate([x0, err, acc.ravel(), np.zeros(5 * self.N)])
            pool.append(m)
            # the ipopt contact node: the kernel's first contact, else the aimed time
            t_c = m["t_contact"] if m.get("t_contact") is not None else t_aim
            evals.append((self.true_value(m), tag, (x0, err, acc), t_c))
        t_falsify = time.perf_counter() - t0
        t1 = time.perf_counter()
        self._common()
        t_build = time.perf_counter() - t1
        t_ipopt = 0.0
        starts = [(tag, v, self.pack(*cand), t_c) for tag, v, cand, t_c in self.seeds(evals)]
        if not starts:  # no structured candidate fits the box: the scenario's own guesses
            starts = [(f"guess {g}", float("nan"), self.guess(g, None), None)
                      for g in self.sc.guesses]
        starts += [(f"random {i}", float("nan"), w, None)
                   for i, w in enumerate(self.random_starts(seed))]
        ipopt_runs = []
        for tag, v0, w0, t_c in starts:
            t1 = time.perf_counter()
            self.build(self.contact_node(t_c if self.objective == "contact" else None))
            t_build += time.perf_counter() - t1
            ts = time.perf_counter()
            lbx, ubx = self.lbx.copy(), self.ubx.copy()
            lbx[self.fixed] = ubx[self.fixed] = w0[self.fixed]
            sol = self.solver(x0=w0, lbx=lbx, ubx=ubx, lbg=self.lbg, ubg=self.ubg)
            stats = self.solver.stats()
            w = np.array(sol["x"]).ravel()
            w[self.fixed] = w0[self.fixed]
            status = str(stats.get("return_status", "?"))
            adm = self.admissible(w)
            m, _ = self.resimulate(w)
            run = {"seed": tag, "status": status, "iterations": int(stats.get("iter_count", -1)),
                   "converged": status in CONVERGED, "admissible": adm,
                   "surrogate_f": float(sol["f"]), "value": self.true_value(m),
                   "start_value": v0,
                   "contact_node_time": self.n_c * self.M * self.dt
                   if self.objective == "contact" else None,
                   "time": time.perf_counter() - ts}
            t_ipopt += run["time"]
            ipopt_runs.append(run)
            if adm:
                m["source"], m["tag"] = ("ipopt (converged)" if run["converged"] else
                                         "ipopt (not converged: a falsification witness)"), tag
                m["ipopt"], m["w"] = status, w
                pool.append(m)
        if not pool:
            raise RuntimeError(f"{self.law}/{self.pset} {self.scenario} {self.objective}: no "
                               "admissible start (the scenario's box holds no point outside "
                               "every zone)")
        # ties: a converged ipopt point first, then the falsifier, then a non-converged one
        rank = {"ipopt (converged)": 0, "falsifier": 1}
        best = dict(min(pool, key=lambda m: (round(self.true_value(m), 9),
                                             rank.get(m["source"], 2))))
        w_best = best.pop("w")
        falsifier_best = min((e[0] for e in evals), default=float("nan"))
        return {"law": self.law, "pset": self.pset, "scenario": self.scenario,
                "objective": self.objective, "d_start": self.dstart, "horizon": self.T,
                "speed": self.sc.speed(), "value": self.true_value(best), "best": best,
                "source": best["source"], "best_tag": best["tag"],
                "ipopt_runs": ipopt_runs,
                "ipopt_converged": any(r["converged"] and r["admissible"] for r in ipopt_runs),
                "falsifier": {"candidates": len(evals), "best_value": falsifier_best},
                "starts": [{"ipopt": r["status"], "surrogate_f": r["surrogate_f"],
                            "value": r["value"]} for r in ipopt_runs],
                "time_falsify": t_falsify, "time_build": t_build, "time_ipopt": t_ipopt,
                "time_total": time.perf_counter() - t0, "_w": w_best}
