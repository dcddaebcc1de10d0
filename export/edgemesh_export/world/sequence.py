"""Casualty motion over time, with a ground-truth motor label (DARPA Triage Challenge levels).

- normal: walking (a circle at gait speed), waving (one or both arms), repeated limb motion
  while lying or sitting. Strong, repeated limb rotations (> 15 degrees per second, often).
- abnormal: one limb moving (one or two slow excursions of a single joint chain) or small
  motions (several limbs swaying by a few degrees).
- absent: still, sitting or lying: breathing-scale chest motion only (about 1 degree).

Frequencies avoid integer Hz so that 1-frame-per-second subsampling (thesis Algorithm 2)
does not alias a motion away, and ``sample_casualty`` draws again until Algorithm 2 on the true
poses gives the label (before session 7, 4 in 10 abnormal casualties read absent on their own
true poses). ``CasualtyMotion.state_at(t)`` gives the pose at time t.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edgemesh.alertness import classify_motor
from edgemesh_export.world import posture as P
from edgemesh_export.world.posture import clip_to_limits, sample_posture_euler, walking_euler

MOTOR_LABELS: tuple[str, ...] = ("normal", "abnormal", "absent")
ACTIVITIES: dict[str, tuple[str, ...]] = {
    "normal": ("walking", "waving", "limb_cycles"),
    "abnormal": ("one_limb", "small_motions"),
    "absent": ("still",),
}
STRIDE_M = 1.4  # metres per gait cycle
# Gait cycles of 0.57-0.82 Hz: far from 1 Hz, which 1 frame-per-second sampling would alias to stillness.
WALK_SPEED_M_S = (0.8, 1.15)
WALK_CIRCLE_RADIUS_M = (2.0, 3.5)
BREATH_HZ = (0.2, 0.35)
BREATH_AMPLITUDE_DEG = 0.8  # chest rise seen as spine rotation
ONE_LIMB_AMPLITUDE_DEG = (18.0, 25.0)  # a single excursion of one joint: above Algorithm 2's 15 degrees
ONE_LIMB_EXCURSIONS = (1, 2)  # per sequence: fewer than the three strong moves that read as normal
# 1-s changes of 2 A sin(pi f) reach Algorithm 2's mild band (10-15 deg); 4-7 deg read absent 63 % of
# the time. Draws that still do not read abnormal are drawn again (sample_casualty).
SMALL_MOTION_AMPLITUDE_DEG = (6.0, 8.0)
MAX_DRAWS = 50  # draws of a casualty before giving up on one that reads as its label
LABEL_CHECK_STEP_S = 0.1  # pose sampling of the label check (the recordings' 10 Hz)
LABEL_CHECK_PHASES_S = (0.0, 0.25, 0.5, 0.75)  # 1-FPS grid origins the label must hold for
LIMB_CHAINS = {  # joints that move together when one limb moves, with their share of the motion
    "left_arm": ((P.L_SHOULDER, 1, -0.6), (P.L_ELBOW, 1, -1.0)),
    "right_arm": ((P.R_SHOULDER, 1, 0.6), (P.R_ELBOW, 1, 1.0)),
    "left_leg": ((P.L_HIP, 0, -0.7), (P.L_KNEE, 0, 1.0)),
    "right_leg": ((P.R_HIP, 0, -0.7), (P.R_KNEE, 0, 1.0)),
}
POSTURES_FOR = {
    "walking": ("walking",),
    "waving": ("standing", "sitting", "kneeling"),
    "limb_cycles": ("lying_supine", "sitting", "lying_side"),
    "one_limb": ("lying_supine", "lying_side", "sitting"),
    "small_motions": ("lying_supine", "lying_prone", "sitting"),
    "still": ("lying_supine", "lying_prone", "lying_side", "sitting"),
}


@dataclass(frozen=True)
class MotionState:
    body_euler_deg: np.ndarray  # (24, 3) row 0 unused
    root_euler_deg: np.ndarray  # (3,) posture root in SMPL's frame
    position_xy: np.ndarray  # (2,) world
    yaw_rad: float
    on_ground: bool  # True: re-seat on the ground each frame (gait); False: keep the first height


@dataclass(frozen=True)
class CasualtyMotion:
    """A casualty's motion for a sequence of ``duration_s`` seconds."""

    motor_label: str
    activity: str
    posture: str
    base_euler_deg: np.ndarray
    root_euler_deg: np.ndarray
    center_xy: np.ndarray
    yaw_rad: float
    params: dict

    def state_at(self, t: float) -> MotionState:
        e = self.base_euler_deg.copy()
        p = self.params
        pos, yaw, on_ground = self.center_xy.copy(), self.yaw_rad, False
        breath = BREATH_AMPLITUDE_DEG * np.sin(2 * np.pi * p["breath_hz"] * t + p["breath_phase"])
        e[P.SPINE3, 0] += breath
        e[P.SPINE2, 0] += 0.5 * breath
        if self.activity == "walking":
            angle = p["angle0"] + p["direction"] * p["speed"] / p["radius"] * t
            pos = self.center_xy + p["radius"] * np.array([np.cos(angle), np.sin(angle)])
            heading = angle + p["direction"] * np.pi / 2
            yaw = heading - np.pi  # the body faces world -x at yaw 0
            e = e + walking_euler(2 * np.pi * p["speed"] / STRIDE_M * t + p["phase"], p["stride_deg"], p["arm_deg"])
            on_ground = True
        elif self.activity == "waving":
            for side, sign in p["arms"]:
                s, el = (P.L_SHOULDER, P.L_ELBOW) if side == "left" else (P.R_SHOULDER, P.R_ELBOW)
                wave = np.sin(2 * np.pi * p["hz"] * t + p["phase"]) + 0.4 * np.sin(2 * np.pi * 1.7 * p["hz"] * t)
                e[s] = [0.0, sign * -20.0, sign * (70.0 + 20.0 * wave)]
                e[el] = [0.0, sign * (-60.0 + 35.0 * wave), 0.0]
        elif self.activity == "limb_cycles":
            for k, chain in enumerate(p["chains"]):
                phase = 2 * np.pi * p["hz"] * t + k * np.pi / 2
                self._move_chain(e, chain, p["amplitude"] * 0.5 * (1 - np.cos(phase)))
        elif self.activity == "one_limb":
            amount = sum(a * _bump(t, start, p["rise_s"], p["fall_s"]) for start, a in p["excursions"])
            self._move_chain(e, p["chain"], amount)
            self._move_chain(e, p["chain"], p["tremor"] * np.sin(2 * np.pi * 0.45 * t))
        elif self.activity == "small_motions":
            for k, chain in enumerate(p["chains"]):
                self._move_chain(e, chain, p["amplitude"] * np.sin(2 * np.pi * p["hz"][k] * t + p["phases"][k]))
        return MotionState(clip_to_limits(e), self.root_euler_deg, pos, yaw, on_ground)

    @staticmethod
    def _move_chain(e: np.ndarray, chain: str, degrees: float) -> None:
        for joint, axis, share in LIMB_CHAINS[chain]:
            e[joint, axis] += share * degrees


def _bump(t: float, start: float, rise: float, fall: float) -> float:
    """0 -> 1 over ``rise`` seconds from ``start``, back to 0 over ``fall`` seconds (raised cosine)."""
    if t < start or t > start + rise + fall:
        return 0.0
    if t < start + rise:
        return 0.5 * (1 - np.cos(np.pi * (t - start) / rise))
    return 0.5 * (1 + np.cos(np.pi * (t - start - rise) / fall))


def reads_as_label(motion: CasualtyMotion, duration_s: float) -> bool:
    """Whether Algorithm 2 on the motion's true rotations (10 Hz) gives its motor label for every phase
    of the 1-FPS grid (0, 0.25, 0.5, 0.75 s: where the runtime's grid starts depends on its first frame).
    A sequence too short for Algorithm 2 to judge (not testable) cannot be checked and passes."""
    times = np.arange(0.0, duration_s, LABEL_CHECK_STEP_S)
    eulers = np.stack([motion.state_at(float(t)).body_euler_deg for t in times])  # (T, 24, 3)
    pose_aa = P.euler_to_axis_angle(eulers).reshape(len(times), 72)
    labels = {str(classify_motor(times, pose_aa, grid_origin_s=phase).label) for phase in LABEL_CHECK_PHASES_S}
    return labels == {motion.motor_label} or labels == {"not_testable"}


def sample_casualty(
    rng: np.random.Generator,
    motor_label: str,
    center_xy: np.ndarray,
    duration_s: float,
    activity: str | None = None,
    posture: str | None = None,
) -> CasualtyMotion:
    """A casualty with ``motor_label`` around ``center_xy`` for a sequence of ``duration_s``, drawn again
    until Algorithm 2 on its true poses agrees with the label (``reads_as_label``): the ground truth's
    label is then one a perfect mesh model would earn."""
    for _ in range(MAX_DRAWS):
        motion = _draw_casualty(rng, motor_label, center_xy, duration_s, activity, posture)
        if reads_as_label(motion, duration_s):
            return motion
    raise ValueError(f"{motor_label} casualty ({activity or 'any activity'}, {posture or 'any posture'}): no draw of "
                     f"{MAX_DRAWS} reads as {motor_label} under Algorithm 2 within {duration_s} s; expected a longer sequence or larger motions")


def _draw_casualty(
    rng: np.random.Generator,
    motor_label: str,
    center_xy: np.ndarray,
    duration_s: float,
    activity: str | None,
    posture: str | None,
) -> CasualtyMotion:
    if motor_label not in MOTOR_LABELS:
        raise ValueError(f"motor_label: expected one of {MOTOR_LABELS}, got {motor_label!r}")
    activity = activity or str(rng.choice(ACTIVITIES[motor_label]))
    if activity not in ACTIVITIES[motor_label]:
        raise ValueError(f"activity for {motor_label}: expected one of {ACTIVITIES[motor_label]}, got {activity!r}")
    posture = posture or str(rng.choice(POSTURES_FOR[activity]))
    euler, root = sample_posture_euler(posture, rng, noise_deg=4.0)
    if activity == "walking":
        euler = np.zeros_like(euler)  # the gait sets the limbs
    chains = list(LIMB_CHAINS)
    params: dict = {"breath_hz": rng.uniform(*BREATH_HZ), "breath_phase": rng.uniform(0, 2 * np.pi)}
    if activity == "walking":
        params |= {
            "radius": rng.uniform(*WALK_CIRCLE_RADIUS_M), "speed": rng.uniform(*WALK_SPEED_M_S),
            "angle0": rng.uniform(0, 2 * np.pi), "direction": float(rng.choice([-1.0, 1.0])),
            "phase": rng.uniform(0, 2 * np.pi), "stride_deg": rng.uniform(20, 32), "arm_deg": rng.uniform(12, 25),
        }
    elif activity == "waving":
        sides = ["left", "right"] if rng.random() < 0.4 else [str(rng.choice(["left", "right"]))]
        params |= {"arms": [(side, 1.0 if side == "left" else -1.0) for side in sides],  # right side mirrored
                   "hz": rng.uniform(0.35, 0.8), "phase": rng.uniform(0, 2 * np.pi)}
    elif activity == "limb_cycles":
        params |= {"chains": list(rng.choice(chains, size=2, replace=False)), "hz": rng.uniform(0.3, 0.6),
                   "amplitude": rng.uniform(30, 45)}
    elif activity == "one_limb":
        count = int(rng.integers(ONE_LIMB_EXCURSIONS[0], ONE_LIMB_EXCURSIONS[1] + 1))
        rise, fall = rng.uniform(0.5, 0.9), rng.uniform(3.0, 4.5)  # slow return: under 15 degrees per second
        span = rise + fall + 0.3  # excursions never overlap (an overlap adds up to one big move)
        starts = [rng.uniform(0.5, max(0.6, duration_s - span))]
        if count > 1 and starts[0] + 2 * span < duration_s:
            starts.append(rng.uniform(starts[0] + span, duration_s - span))
        params |= {"chain": str(rng.choice(chains)), "rise_s": rise, "fall_s": fall, "tremor": rng.uniform(0.5, 1.5),
                   "excursions": [(float(s), float(rng.uniform(*ONE_LIMB_AMPLITUDE_DEG))) for s in starts]}
    elif activity == "small_motions":
        picked = list(rng.choice(chains, size=2, replace=False))
        params |= {"chains": picked, "amplitude": rng.uniform(*SMALL_MOTION_AMPLITUDE_DEG),
                   "hz": rng.uniform(0.25, 0.45, size=2), "phases": rng.uniform(0, 2 * np.pi, size=2)}
    return CasualtyMotion(
        motor_label=motor_label, activity=activity, posture=posture, base_euler_deg=euler, root_euler_deg=root,
        center_xy=np.asarray(center_xy, dtype=np.float64), yaw_rad=float(rng.uniform(0, 2 * np.pi)), params=params,
    )
