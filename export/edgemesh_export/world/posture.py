"""A pose prior over casualty postures, within joint limits.

Postures are written as per-joint Euler angles (degrees, intrinsic x-y-z, SMPL's frame: Y up,
facing +Z, the body's left = +X) for the left side; the right side mirrors them
(x, y, z) -> (x, -y, -z) unless a posture is asymmetric. SMPL sign conventions used here:
hip flexion (thigh forward) is -x, knee flexion +x, spine/neck forward bend +x, left
shoulder down is -z (up +z), left shoulder forward is -y, left elbow flexion is -y.
``sample_posture`` adds noise, clips every joint to ``JOINT_LIMITS_DEG`` and returns the
body pose as axis-angle plus the root orientation of the posture (upright, supine, ...).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy.spatial.transform import Rotation

POSTURES: tuple[str, ...] = (
    "standing", "walking", "sitting", "lying_supine", "lying_prone", "lying_side", "kneeling", "arms_raised",
)
L_HIP, R_HIP, SPINE1, L_KNEE, R_KNEE, SPINE2, L_ANKLE, R_ANKLE, SPINE3 = 1, 2, 3, 4, 5, 6, 7, 8, 9
L_FOOT, R_FOOT, NECK, L_COLLAR, R_COLLAR, HEAD, L_SHOULDER, R_SHOULDER = 10, 11, 12, 13, 14, 15, 16, 17
L_ELBOW, R_ELBOW, L_WRIST, R_WRIST, L_HAND, R_HAND = 18, 19, 20, 21, 22, 23
LEFT_RIGHT = ((L_HIP, R_HIP), (L_KNEE, R_KNEE), (L_ANKLE, R_ANKLE), (L_FOOT, R_FOOT), (L_COLLAR, R_COLLAR),
              (L_SHOULDER, R_SHOULDER), (L_ELBOW, R_ELBOW), (L_WRIST, R_WRIST), (L_HAND, R_HAND))

# Per joint (min, max) degrees for Euler x, y, z; right-side limits are mirrored from the left.
_LEFT_LIMITS = {
    L_HIP: ((-125, 40), (-40, 40), (-30, 60)),
    L_KNEE: ((0, 150), (-5, 5), (-5, 5)),
    L_ANKLE: ((-30, 50), (-20, 20), (-20, 20)),
    L_FOOT: ((-20, 20), (-10, 10), (-10, 10)),
    SPINE1: ((-25, 40), (-25, 25), (-20, 20)),
    SPINE2: ((-20, 30), (-20, 20), (-15, 15)),
    SPINE3: ((-20, 30), (-20, 20), (-15, 15)),
    NECK: ((-40, 50), (-60, 60), (-30, 30)),
    HEAD: ((-30, 30), (-40, 40), (-20, 20)),
    L_COLLAR: ((-15, 15), (-20, 20), (-30, 20)),
    L_SHOULDER: ((-90, 90), (-110, 60), (-95, 100)),
    L_ELBOW: ((-40, 40), (-150, 0), (-15, 15)),
    L_WRIST: ((-60, 60), (-30, 30), (-60, 60)),
    L_HAND: ((-20, 20), (-20, 20), (-20, 20)),
}


def _build_limits() -> np.ndarray:
    limits = np.zeros((24, 3, 2))
    limits[0] = [[-180, 180]] * 3  # the root is set by the posture, not limited here
    for joint, lim in _LEFT_LIMITS.items():
        limits[joint] = lim
    for left, right in LEFT_RIGHT:
        lim = limits[left].copy()
        limits[right, 0] = lim[0]
        limits[right, 1:] = -lim[1:, ::-1]  # mirrored y and z: [a, b] -> [-b, -a]
    return limits


JOINT_LIMITS_DEG = _build_limits()  # (24, 3, 2)
# Tighter (left-side, mirrored) ranges where a posture would push limbs into the ground: lying on
# the back a hip may only flex and a knee bend a little; lying face down a hip may only extend and
# the elbows (which bend towards the ground) stay nearly straight.
POSTURE_LIMITS_DEG = {
    "lying_supine": {L_HIP: (-25, 0), L_KNEE: (0, 20)},
    "lying_prone": {L_HIP: (0, 12), L_KNEE: (0, 35), L_ELBOW: (-15, 0)},
}
_POSTURE_AXIS = {L_HIP: 0, L_KNEE: 0, L_ELBOW: 1}  # the axis each posture range limits
POSE_NOISE_DEG = 6.0  # 1-sigma per-angle noise added to every posture template
MIRROR = np.array([1.0, -1.0, -1.0])


def _mirror_left(euler: np.ndarray) -> None:
    for left, right in LEFT_RIGHT:
        euler[right] = euler[left] * MIRROR


def _arms_down(e: np.ndarray, rng: np.random.Generator) -> None:
    e[L_SHOULDER] = [0, rng.uniform(-20, 10), rng.uniform(-80, -60)]
    e[L_ELBOW] = [0, rng.uniform(-35, -5), 0]


def _standing(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    e = np.zeros((24, 3))
    e[L_HIP] = [rng.uniform(-10, 5), 0, rng.uniform(0, 8)]
    e[L_KNEE] = [rng.uniform(0, 10), 0, 0]
    _arms_down(e, rng)
    _mirror_left(e)
    return e, np.array([rng.normal(0, 3), 0.0, rng.normal(0, 3)])


def walking_euler(phase_rad: float, stride_deg: float = 25.0, arm_swing_deg: float = 20.0) -> np.ndarray:
    """Body Euler angles (24, 3) of a gait cycle at ``phase_rad`` (also used by sequences)."""
    e = np.zeros((24, 3))
    s = np.sin(phase_rad)
    e[L_HIP, 0] = -stride_deg * s
    e[R_HIP, 0] = stride_deg * s
    e[L_KNEE, 0] = 5 + 50 * max(0.0, np.sin(phase_rad + 1.2))  # swing leg bends (about 55 degrees peak)
    e[R_KNEE, 0] = 5 + 50 * max(0.0, np.sin(phase_rad + 1.2 + np.pi))
    e[L_ANKLE, 0] = 8 * np.sin(phase_rad - 0.8)
    e[R_ANKLE, 0] = -8 * np.sin(phase_rad - 0.8)
    e[L_SHOULDER] = [0, arm_swing_deg * s, -72]  # arms swing against the legs
    e[R_SHOULDER] = [0, arm_swing_deg * s, 72]
    e[L_ELBOW, 1] = -15 - 10 * max(0.0, -s)
    e[R_ELBOW, 1] = 15 + 10 * max(0.0, s)
    e[SPINE2, 1] = 4 * s  # torso counter-rotation
    return e


def _walking(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    e = walking_euler(rng.uniform(0, 2 * np.pi), rng.uniform(15, 35), rng.uniform(10, 30))
    return e, np.array([rng.uniform(0, 6), 0.0, 0.0])


def _sitting(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    e = np.zeros((24, 3))
    if rng.random() < 0.5:  # long sit: legs straight out in front, heels and buttocks on the ground
        e[L_HIP] = [rng.uniform(-95, -85), 0, rng.uniform(0, 15)]
        e[L_KNEE] = [rng.uniform(0, 15), 0, 0]
        lean = rng.uniform(-5, 8)
    else:  # knees up, leaning back on the hands: thighs point up, shins down to the feet
        e[L_HIP] = [rng.uniform(-125, -110), 0, rng.uniform(5, 20)]
        e[L_KNEE] = [rng.uniform(40, 70), 0, 0]
        lean = rng.uniform(-15, -5)
    e[SPINE2, 0] = rng.uniform(0, 15)
    e[L_SHOULDER] = [0, rng.uniform(-40, 10), rng.uniform(-80, -55)]
    e[L_ELBOW] = [0, rng.uniform(-60, -10), 0]
    _mirror_left(e)
    return e, np.array([lean, 0.0, 0.0])


def _lying_pose(rng: np.random.Generator) -> np.ndarray:
    e = np.zeros((24, 3))
    e[L_HIP] = [rng.uniform(-15, 5), 0, rng.uniform(0, 15)]
    e[L_KNEE] = [rng.uniform(0, 25), 0, 0]
    if rng.random() < 0.6:  # arms along the body
        e[L_SHOULDER] = [0, 0, rng.uniform(-85, -55)]
    else:  # arms out or up beside the head
        e[L_SHOULDER] = [0, 0, rng.uniform(-20, 80)]
    e[L_ELBOW] = [0, rng.uniform(-60, 0), 0]
    _mirror_left(e)
    return e


def _lying_supine(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    e = _lying_pose(rng)
    e[NECK, 1] = rng.uniform(-30, 30)
    return e, np.array([-90.0 + rng.normal(0, 3), 0.0, rng.normal(0, 3)])


def _lying_prone(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    e = _lying_pose(rng)
    e[NECK, 1] = rng.choice([-1.0, 1.0]) * rng.uniform(40, 60)  # face turned to one side
    return e, np.array([90.0 + rng.normal(0, 3), 0.0, rng.normal(0, 3)])


def _lying_side(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    e = np.zeros((24, 3))
    e[L_HIP] = [rng.uniform(-70, -20), 0, rng.uniform(0, 10)]  # upper leg drawn forward
    e[L_KNEE] = [rng.uniform(30, 90), 0, 0]
    e[R_HIP] = [rng.uniform(-30, 0), 0, 0]
    e[R_KNEE] = [rng.uniform(0, 40), 0, 0]
    e[L_SHOULDER] = [0, rng.uniform(-80, -30), rng.uniform(-60, -20)]
    e[R_SHOULDER] = [0, rng.uniform(30, 80), rng.uniform(20, 60)]
    e[L_ELBOW, 1] = rng.uniform(-90, -20)
    e[R_ELBOW, 1] = rng.uniform(20, 90)
    side = rng.choice([-1.0, 1.0])
    return e, np.array([rng.normal(0, 3), 0.0, side * 90.0 + rng.normal(0, 4)])


def _kneeling(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    e = np.zeros((24, 3))
    e[L_HIP] = [rng.uniform(-30, -5), 0, rng.uniform(0, 10)]
    e[L_KNEE] = [rng.uniform(95, 125), 0, 0]
    e[L_ANKLE] = [rng.uniform(20, 45), 0, 0]
    _arms_down(e, rng)
    _mirror_left(e)
    if rng.random() < 0.4:  # on one knee
        e[R_HIP] = [rng.uniform(-100, -80), 0, -5]
        e[R_KNEE] = [rng.uniform(80, 100), 0, 0]
        e[R_ANKLE] = [0, 0, 0]
    return e, np.array([rng.normal(0, 3), 0.0, 0.0])


def _arms_raised(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    e, root = _standing(rng)
    e[L_SHOULDER] = [0, rng.uniform(-30, 10), rng.uniform(40, 95)]
    e[L_ELBOW] = [0, rng.uniform(-70, -5), 0]
    if rng.random() < 0.5:
        e[R_SHOULDER] = e[L_SHOULDER] * MIRROR
        e[R_ELBOW] = e[L_ELBOW] * MIRROR
    return e, root


TEMPLATES: dict[str, Callable[[np.random.Generator], tuple[np.ndarray, np.ndarray]]] = {
    "standing": _standing, "walking": _walking, "sitting": _sitting, "lying_supine": _lying_supine,
    "lying_prone": _lying_prone, "lying_side": _lying_side, "kneeling": _kneeling, "arms_raised": _arms_raised,
}


def clip_to_limits(euler_deg: np.ndarray) -> np.ndarray:
    """Clip body Euler angles (24, 3) to ``JOINT_LIMITS_DEG`` (the root row is left as is)."""
    out = np.clip(euler_deg, JOINT_LIMITS_DEG[..., 0], JOINT_LIMITS_DEG[..., 1])
    out[0] = euler_deg[0]
    return out


def euler_to_axis_angle(euler_deg: np.ndarray) -> np.ndarray:
    """Euler angles (..., 3) degrees, intrinsic x-y-z -> axis-angle (..., 3)."""
    shape = euler_deg.shape
    rot = Rotation.from_euler("XYZ", euler_deg.reshape(-1, 3), degrees=True)
    return rot.as_rotvec().reshape(shape)


def sample_posture_euler(
    posture: str, rng: np.random.Generator, noise_deg: float = POSE_NOISE_DEG
) -> tuple[np.ndarray, np.ndarray]:
    """Body Euler angles (24, 3) in degrees within limits, row 0 zero, and the root Euler (3,)."""
    if posture not in TEMPLATES:
        raise ValueError(f"posture: expected one of {list(POSTURES)}, got {posture!r}")
    euler, root = TEMPLATES[posture](rng)
    euler = euler + rng.normal(0.0, noise_deg, size=euler.shape) * (euler != 0) + rng.normal(0.0, noise_deg / 3, euler.shape)
    euler[0] = 0.0
    euler = clip_to_limits(euler)
    for joint, (lo, hi) in POSTURE_LIMITS_DEG.get(posture, {}).items():
        axis = _POSTURE_AXIS[joint]
        euler[joint, axis] = np.clip(euler[joint, axis], lo, hi)
        right = dict(LEFT_RIGHT)[joint]
        sign = 1.0 if axis == 0 else -1.0  # mirrored y and z flip sign
        r_lo, r_hi = (lo, hi) if sign > 0 else (-hi, -lo)
        euler[right, axis] = np.clip(euler[right, axis], r_lo, r_hi)
    return euler, root


def sample_posture(posture: str, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Body pose axis-angle (24, 3) (row 0 zero) and the posture's root rotation (3, 3) in SMPL's frame."""
    euler, root = sample_posture_euler(posture, rng)
    return euler_to_axis_angle(euler), Rotation.from_euler("XYZ", root, degrees=True).as_matrix()
