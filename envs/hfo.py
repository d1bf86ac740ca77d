"""Half Field Offense 2v2, ``backend=builtin``: HFO's rules re-implemented in Python.

**This is not the rcssserver binary.** It re-implements, from HFO's and rcssserver's
published defaults (docs/design.md, "Domains"), the field, the reset, the referee and its order, the
physics constants and update equations, the 2v2 high-level state (24 features) and the
five high-level actions, with hand-written defenders in place of agent2d's goalie and
centre back and noise-free perception (HFO's ``--fullstate``). Absolute goal rates differ
from the paper's.

- Field: the attacking half, x in [0, 52.5] m, |y| <= 34 m; goal mouth |y| <= 7.01 m at
  x = 52.5; one cycle is 100 ms.
- Reset: ball at ``x ~ U(ball_x) * 52.5``, ``y ~ U(ball_y) * 34``; with
  ``offense_on_ball`` the controlled attacker stands at (ball_x - 0.1, ball_y), otherwise
  it too is placed by an offset; the other attacker at ball + 5.25 m * (o + U(-0.5, 0.5)^2)
  with o the first of a shuffled list (+-1, +-1), (0, +-2), (+-2, +-2) (our reading of
  HFO's 10.5 m offset), clipped to the field; goalie at (52.5, 0); the other defender at
  x ~ U(42, 52.5), y ~ U(-27.2, 27.2).
- Referee each cycle, in order: GOAL (the ball crosses x = 52.5 between the posts);
  OUT_OF_BOUNDS (the ball leaves the half, the halfway line included); CAPTURED_BY_DEFENSE
  (a defender within kickable distance for 2 cycles, or the goalie at once); OUT_OF_TIME
  (ball untouched for 100 cycles, or 500 cycles). Reward +1 for a goal, -1 otherwise.
- Physics (rcssserver defaults): accelerations clipped (ball 2.7, player 1.0), added to
  the velocity, speed clipped (ball 3.0, player 1.05), uniform noise of ``rand * |v|``
  per axis (ball 0.05, player 0.1) when ``noise``, move, then decay (ball 0.94, player
  0.4). Dash power in [-100, 100] times 0.006; kick power times 0.027 times
  ``1 - 0.25 dir_diff / pi - 0.25 dist / 0.7``; kickable distance 1.085 m; stamina 8000,
  a dash costs its power, recovery 45 per cycle. Simplification: a player turns and
  dashes in the same cycle.
- Actions (Discrete(5)): SHOOT, PASS, DRIBBLE, MOVE, GO_TO_BALL. The agent controls the
  attacker closest to the ball; the other attacker plays MOVE.
- Task parameters: ``ball_x`` = (min, max) and ``ball_y`` = (min, max) as fractions of
  the half's length and half-width, ``offense_on_ball`` (0 or 1).
- ``hold_agent=True``: the controlled attacker takes no action whatever it is told (the
  agent that does nothing, whose performance starts friction's window).
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from envs._task import play, pool_key
from envs.hfo_task import (ACTIONS, DEFAULT_TASK, DRIBBLE, GO_TO_BALL,  # noqa: F401
                           MAX_CYCLES, MOVE, N_ACTIONS, N_FEATURES, PASS, SHOOT,
                           UNTOUCHED_CYCLES, update_task)

LENGTH, HALF_WIDTH, GOAL_HALF = 52.5, 34.0, 7.01
MAX_DIST = math.hypot(LENGTH, 2 * HALF_WIDTH)
BALL = {"decay": 0.94, "speed_max": 3.0, "accel_max": 2.7, "size": 0.085, "rand": 0.05}
PLAYER = {"decay": 0.4, "speed_max": 1.05, "accel_max": 1.0, "size": 0.3, "rand": 0.1}
DASH_POWER_RATE, KICK_POWER_RATE, KICKABLE_MARGIN = 0.006, 0.027, 0.7
KICKABLE = PLAYER["size"] + BALL["size"] + KICKABLE_MARGIN  # 1.085 m
STAMINA_MAX, STAMINA_INC = 8000.0, 45.0
IN_GAME, GOAL, CAPTURED_BY_DEFENSE, OUT_OF_BOUNDS, OUT_OF_TIME = (
    "IN_GAME", "GOAL", "CAPTURED_BY_DEFENSE", "OUT_OF_BOUNDS", "OUT_OF_TIME")
OFFSETS = [(1, 1), (1, -1), (-1, 1), (-1, -1), (0, 2), (0, -2), (2, 2), (2, -2), (-2, 2), (-2, -2)]
UNUMS = {"attacker": (7, 11), "goalie": 1, "defender": 2}


# The 24 features' ranges, each mapped linearly onto [-1, 1] (HFO's normalisation):
# self x, y, body angle; ball x, y; can kick; goal distance, angle; open goal angle;
# nearest opponent distance; teammate's open goal angle, nearest opponent distance; pass
# opening angle; teammate x, y, unum; goalie x, y, unum; defender x, y, unum; last action
# success; stamina.
_X, _Y, _PI = (0, LENGTH), (-HALF_WIDTH, HALF_WIDTH), (-math.pi, math.pi)
_RANGES = [_X, _Y, _PI, _X, _Y, (0, 1), (0, MAX_DIST), _PI, (0, math.pi), (0, MAX_DIST),
           (0, math.pi), (0, MAX_DIST), (0, math.pi), _X, _Y, (0, 11), _X, _Y, (0, 11),
           _X, _Y, (0, 11), (0, 1), (0, STAMINA_MAX)]
FEATURE_LO = np.array([lo for lo, _ in _RANGES])
FEATURE_SCALE = 2.0 / np.array([hi - lo for lo, hi in _RANGES])


def _angle_norm(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


class Body:
    __slots__ = ("x", "y", "vx", "vy", "angle", "stamina", "p")

    def __init__(self, x, y, p, angle=0.0):
        self.x, self.y, self.vx, self.vy = float(x), float(y), 0.0, 0.0
        self.angle, self.stamina, self.p = angle, STAMINA_MAX, p

    def dist(self, o) -> float:
        return math.hypot(o.x - self.x, o.y - self.y)

    def push(self, ax, ay):
        """rcssserver's order: clip the acceleration, add it, clip the speed."""
        a = math.hypot(ax, ay)
        if a > self.p["accel_max"]:
            ax, ay = ax * self.p["accel_max"] / a, ay * self.p["accel_max"] / a
        self.vx += ax
        self.vy += ay
        s = math.hypot(self.vx, self.vy)
        if s > self.p["speed_max"]:
            self.vx, self.vy = self.vx * self.p["speed_max"] / s, self.vy * self.p["speed_max"] / s

    def move(self, u=None):
        """Noise (``u``: two uniforms in [-1, 1]), move, then decay."""
        if u is not None:
            r = self.p["rand"] * math.hypot(self.vx, self.vy)
            self.vx += r * u[0]
            self.vy += r * u[1]
        self.x += self.vx
        self.y += self.vy
        self.vx *= self.p["decay"]
        self.vy *= self.p["decay"]


class HFO(gym.Env):
    """2v2 Half Field Offense, the builtin backend (see the module docstring)."""

    metadata = {"render_modes": []}

    def __init__(self, noise: bool = True, max_cycles: int = MAX_CYCLES,
                 hold_agent: bool = False):
        self.noise = bool(noise)
        self.hold_agent = bool(hold_agent)  # the controlled attacker neither dashes nor kicks
        self.max_cycles = int(max_cycles)
        self.observation_space = spaces.Box(-2.0, 1.0, (N_FEATURES,), np.float32)
        self.action_space = spaces.Discrete(N_ACTIONS)
        self._task = dict(DEFAULT_TASK)

    # -- task ---------------------------------------------------------------------------
    def set_task(self, params: dict) -> None:
        self._task = update_task(self._task, params)

    # -- reset --------------------------------------------------------------------------
    def _clip_field(self, x, y):
        return min(max(x, 0.5), LENGTH - 0.5), min(max(y, -HALF_WIDTH + 0.5), HALF_WIDTH - 0.5)

    def _offset(self, bx, by):
        o = OFFSETS[int(self.np_random.integers(len(OFFSETS)))]
        u = self.np_random.uniform(-0.5, 0.5, 2)
        return self._clip_field(bx + 5.25 * (o[0] + u[0]), by + 5.25 * (o[1] + u[1]))

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        rng, t = self.np_random, self._task
        bx = rng.uniform(*t["ball_x"]) * LENGTH
        by = rng.uniform(*t["ball_y"]) * HALF_WIDTH
        bx, by = min(max(bx, 0.2), LENGTH - 1.0), by
        self.ball = Body(bx, by, BALL)
        first = (bx - 0.1, by) if int(t["offense_on_ball"]) else self._offset(bx, by)
        self.attackers = [Body(*first, PLAYER), Body(*self._offset(bx, by), PLAYER)]
        self.goalie = Body(LENGTH, 0.0, PLAYER, angle=math.pi)
        self.defender = Body(rng.uniform(42.0, LENGTH), rng.uniform(-27.2, 27.2), PLAYER,
                             angle=math.pi)
        for a in self.attackers:
            a.angle = math.atan2(-a.y, LENGTH - a.x)
        self.cycle = 0
        self.last_touch = 0
        self.defender_close = 0
        self.last_action_ok = True
        self.status = IN_GAME
        self.controlled = self._closest_attacker()
        return self._features(), {"status": self.status}

    def _closest_attacker(self) -> int:
        return int(self.attackers[1].dist(self.ball) < self.attackers[0].dist(self.ball))

    # -- skills -------------------------------------------------------------------------
    def _kickable(self, p: Body) -> bool:
        return p.dist(self.ball) <= KICKABLE

    def _dash_to(self, p: Body, tx, ty, power=100.0):
        dx, dy = tx - p.x, ty - p.y
        d = math.hypot(dx, dy)
        if d < 0.3:
            return
        p.angle = math.atan2(dy, dx)
        power = min(power, p.stamina)
        p.stamina -= power
        a = power * DASH_POWER_RATE
        p.push(a * dx / d, a * dy / d)

    def _kick_to(self, p: Body, tx, ty, speed: float) -> bool:
        """Kick so the ball leaves toward (tx, ty) at up to ``speed``; False if not
        kickable."""
        if not self._kickable(p):
            return False
        b = self.ball
        dist = max(0.0, p.dist(b) - PLAYER["size"] - BALL["size"])
        dir_diff = abs(_angle_norm(math.atan2(b.y - p.y, b.x - p.x) - p.angle))
        eff = 1.0 - 0.25 * dir_diff / math.pi - 0.25 * dist / KICKABLE_MARGIN
        dx, dy = tx - b.x, ty - b.y
        d = math.hypot(dx, dy) or 1.0
        # the velocity wanted, less what the ball has; the kick's power caps it
        want_x, want_y = speed * dx / d - b.vx, speed * dy / d - b.vy
        need = math.hypot(want_x, want_y)
        most = 100.0 * KICK_POWER_RATE * eff
        k = min(1.0, most / need) if need > 0 else 0.0
        b.push(want_x * k, want_y * k)
        self.last_touch = self.cycle
        return True

    def _best_shot(self, p: Body) -> float:
        """The goal-mouth y with the widest clearance from the defenders' directions."""
        best_y, best_gap = 0.0, -1.0
        for y in np.linspace(-GOAL_HALF + 0.5, GOAL_HALF - 0.5, 9):
            a = math.atan2(y - p.y, LENGTH - p.x)
            gap = min(abs(_angle_norm(math.atan2(o.y - p.y, o.x - p.x) - a))
                      for o in (self.goalie, self.defender))
            if gap > best_gap:
                best_y, best_gap = float(y), gap
        return best_y

    def _move(self, i: int):
        """MOVE: intercept if fastest to the ball, else take a formation position."""
        p, mate = self.attackers[i], self.attackers[1 - i]
        if p.dist(self.ball) <= mate.dist(self.ball):
            self._dash_to(p, self.ball.x, self.ball.y)
        else:
            side = 1.0 if self.ball.y <= 0 else -1.0
            tx = min(LENGTH - 8.0, self.ball.x + 8.0)
            ty = max(-20.0, min(20.0, self.ball.y + side * 10.0))
            self._dash_to(p, tx, ty, power=60.0)

    def _act(self, i: int, action: int) -> bool:
        p, mate = self.attackers[i], self.attackers[1 - i]
        if action == SHOOT:
            return self._kick_to(p, LENGTH + 1.0, self._best_shot(p), BALL["speed_max"])
        if action == PASS:
            d = p.dist(mate)
            return self._kick_to(p, mate.x, mate.y, min(BALL["speed_max"], 0.06 * d + 0.5))
        if action == DRIBBLE:
            if self._kickable(p):
                self._kick_to(p, LENGTH, self._best_shot(p), 0.8)
                return True
            self._dash_to(p, self.ball.x, self.ball.y)
            return True
        if action == MOVE:
            self._move(i)
            return True
        self._dash_to(p, self.ball.x, self.ball.y)  # GO_TO_BALL
        return True

    def _defend(self):
        b, g, d = self.ball, self.goalie, self.defender
        # goalie: on the line from the goal centre to the ball, 1.5 m out, inside the posts
        ang = math.atan2(b.y, b.x - LENGTH)
        gx = LENGTH + 1.5 * math.cos(ang)
        gy = max(-GOAL_HALF + 1.0, min(GOAL_HALF - 1.0, 1.5 * math.sin(ang)))
        if b.x > LENGTH - 16.5 and abs(b.y) < 20.0 and g.dist(b) < 6.0:
            gx, gy = b.x, b.y  # come out for a ball in the box
        self._dash_to(g, gx, gy)
        # defender: intercept the ball (a few cycles ahead) when the ball is near it,
        # else mark the space between the ball and the goal
        px, py = b.x + 3 * b.vx, b.y + 3 * b.vy
        if d.dist(b) < 15.0:
            self._dash_to(d, px, py)
        else:
            self._dash_to(d, (px + LENGTH) / 2, py / 2, power=70.0)

    # -- referee ------------------------------------------------------------------------
    def _referee(self) -> str:
        b = self.ball
        if b.x >= LENGTH and abs(b.y) <= GOAL_HALF:
            return GOAL
        if b.x <= 0.0 or b.x >= LENGTH or abs(b.y) >= HALF_WIDTH:
            return OUT_OF_BOUNDS
        if self.goalie.dist(b) <= KICKABLE:
            return CAPTURED_BY_DEFENSE
        self.defender_close = self.defender_close + 1 if self.defender.dist(b) <= KICKABLE else 0
        if self.defender_close >= 2:
            return CAPTURED_BY_DEFENSE
        if self.cycle - self.last_touch >= UNTOUCHED_CYCLES or self.cycle >= self.max_cycles:
            return OUT_OF_TIME
        return IN_GAME

    def step(self, action):
        if not (isinstance(action, (int, np.integer)) or getattr(action, "shape", None) == ()) \
                or not 0 <= int(action) < 5 or int(action) != action:
            raise ValueError(f"action must be one of 0..4 ({', '.join(ACTIONS)}), got {action!r}")
        if self.status != IN_GAME:
            raise RuntimeError("step() after the episode ended; call reset()")
        i = self.controlled
        self.last_action_ok = True if self.hold_agent else self._act(i, int(action))
        self._move(1 - i)
        self._defend()
        bodies = (self.ball, *self.attackers, self.goalie, self.defender)
        if self.noise:
            u = self.np_random.uniform(-1.0, 1.0, (5, 2)).tolist()
            for body, uk in zip(bodies, u):
                body.move(uk)
        else:
            for body in bodies:
                body.move()
        for p in (*self.attackers, self.goalie, self.defender):
            p.x, p.y = self._clip_field(p.x, p.y) if p is not self.goalie else (
                min(max(p.x, LENGTH - 16.5), LENGTH), min(max(p.y, -20.0), 20.0))
            p.stamina = min(STAMINA_MAX, p.stamina + STAMINA_INC)
        self.cycle += 1
        self.status = self._referee()
        self.controlled = self._closest_attacker()
        done = self.status != IN_GAME
        reward = (1.0 if self.status == GOAL else -1.0) if done else 0.0
        return self._features(), reward, done, False, {
            "status": self.status, "is_success": self.status == GOAL}

    # -- state --------------------------------------------------------------------------
    def _open_angle(self, p: Body, opponents) -> float:
        """The largest angle of the goal mouth seen from p that no opponent blocks."""
        lo = math.atan2(-GOAL_HALF - p.y, LENGTH - p.x)
        hi = math.atan2(GOAL_HALF - p.y, LENGTH - p.x)
        blocks = []
        for o in opponents:
            d = p.dist(o)
            if d < 1e-6 or o.x < p.x:
                continue
            c = math.atan2(o.y - p.y, o.x - p.x)
            w = math.atan(PLAYER["size"] * 2 / d)
            blocks.append((c - w, c + w))
        best, start = 0.0, lo
        for a, b in sorted(blocks):
            if a > start:
                best = max(best, min(a, hi) - start)
            start = max(start, b)
            if start >= hi:
                break
        if start < hi:
            best = max(best, hi - start)
        return best

    def _features(self) -> np.ndarray:
        me, mate = self.attackers[self.controlled], self.attackers[1 - self.controlled]
        opps = (self.goalie, self.defender)
        b = self.ball
        gd = math.hypot(LENGTH - me.x, -me.y)
        ga = math.atan2(-me.y, LENGTH - me.x)
        near_me = min(me.dist(o) for o in opps)
        near_mate = min(mate.dist(o) for o in opps)
        pass_dir = math.atan2(mate.y - me.y, mate.x - me.x)
        in_lane = [abs(_angle_norm(math.atan2(o.y - me.y, o.x - me.x) - pass_dir))
                   for o in opps if me.dist(o) < me.dist(mate)]
        pass_open = min(in_lane) if in_lane else math.pi
        raw = [
            me.x, me.y, me.angle, b.x, b.y, 1.0 if self._kickable(me) else 0.0,
            gd, ga, self._open_angle(me, opps), near_me, self._open_angle(mate, opps),
            near_mate, pass_open, mate.x, mate.y, UNUMS["attacker"][1 - self.controlled],
            self.goalie.x, self.goalie.y, UNUMS["goalie"],
            self.defender.x, self.defender.y, UNUMS["defender"],
            1.0 if self.last_action_ok else 0.0, me.stamina,
        ]
        f = (np.array(raw) - FEATURE_LO) * FEATURE_SCALE - 1.0
        return np.clip(np.array(f, np.float32), -1.0, 1.0)


def evaluate(policy, episodes: int = 100, seed: int = 0, **env_kwargs) -> dict:
    """The goal probability on the target task."""
    # on its own task, HFO's default trial: the target; the real server's trials one
    # after another (each env is a server process)
    runs = play(lambda: make(**env_kwargs), policy, range(seed, seed + episodes),
                key=pool_key("hfo", **env_kwargs),
                at_once=1 if env_kwargs.get("backend") == "real" else None)
    goals = [float(r["success"]) for r in runs]
    return {"metric": float(np.mean(goals)), "goal": float(np.mean(goals)), "episodes": episodes}


def make(backend: str = "builtin", **kwargs):
    """``backend``: ``builtin`` (this module) or ``real`` (``envs.hfo_real``, needs HFO)."""
    if backend == "builtin":
        return HFO(**kwargs)
    if backend == "real":
        from envs.hfo_real import RealHFO
        return RealHFO(**kwargs)
    raise ValueError(f"hfo backend must be 'builtin' or 'real', got {backend!r}")
