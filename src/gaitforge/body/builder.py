"""The creature from a genome: its bodies, joints, geoms and actuators, added to a given MjSpec.

Only the creature: the scene (arena, contact sensors against its floor), compiling and MJCF
export are ``world.scene``'s.  The genome's body plan (``body.plan``) gives the parts: bodies in a tree
rooted at its root part (free joint ``root``; the quadruped's 12 parts, rooted at the torso).  Every other part hangs on its parent by three limited hinges about the
part's x, y, z axes (world-aligned at rest), the MuJoCo counterpart of Unity's
CharacterJoint.  Mass and inertia come from the capsule geoms at fixed density.

Tapered limbs (``body.tapered``, the plan's ``variant(tapered=True)``): each part's geom is instead a mesh
``<part>_mesh`` of points on its two end spheres (``geometry.round_cone_vertices``: radius r0 sx at the
joint end, r0 sz at the other) with one fixed triangulation of them (``round_cone_faces``, so every genome's
model has one size).  MuJoCo collides with their convex hull and takes mass and inertia from it (at the same
density).  The points are in the part's body frame; the compiler moves the geom's frame to the mesh's centre
of mass.

Folded parts (a plan whose part count is a gene, ``plans/segmented.py``): every genome's model has every part of
the plan, so all share one layout (nq, nv, nu, nbody, ngeom, sensors, bounding volumes: mjData's size), and a part
the genome's placement lists in ``folded`` is folded away: its geom (the placement's ``FOLDED_RADIUS`` capsule)
touches nothing (contype 0, conaffinity ``FOLDED_CONAFFINITY``: not 0, which would drop it from its body's bounding
volume tree and change mjData's size), has alpha 0 and mass ``FOLDED_MASS``; its hinges are locked (range
+-``FOLDED_RANGE_RAD``, no spring) and its actuators' gear is 0.  ``set_genome`` rewrites these for the plan's
``foldable`` parts only (others keep what ``add_creature`` gave them: plans without folding build the models they
built before).

Actuation, 3 actions per actuated part (33 for the quadruped) in [-1, 1] in every mode, in the plan's
``actuated_parts`` x (x, y, z) order:

- ``joint_motor`` (default): a motor on each hinge, equal and opposite torques on the
  part and its parent;
- ``limb_torque``: the seed's external torque on each part about its own axes
  (a site-transmission motor: the reaction goes to the world, so the body can spin);
- ``pd_target``: a PD servo on each hinge towards a target angle, ``ctrl * (hinge limit)`` about
  the rest pose (0 = stand as built), with gains ``pd_kp`` / ``pd_kv`` per ref_area of the part's
  cross-section, its torque clipped to the same peak torque as the motors;
- ``muscle``: two MuJoCo muscles on each hinge, pulling only, an antagonist pair: ``<joint>_agonist``
  (gear -1: its pull turns the joint positive) and ``<joint>_antagonist`` (gear +1: negative), each
  with control in [0, 1] (the model has 2 actuators per action, agonist first).  Action a drives the
  pair as (max(a, 0), max(-a, 0)) (``muscle_controls``; the batch does it in its step kernel), or with a
  ``muscle_tone`` t as t + (1 - t) of those: both muscles then pull at rest, and their force-length-velocity
  curves resist a hinge's motion as a co-contracted pair does (stiffness and damping).  Peak
  active force F0 = the part's peak torque (N m, the gear is unit); MuJoCo's force-length-velocity
  curves scale it (0.5 F0 at the ends of the hinge's range, F0 mid-range), activation follows the
  control with time constants ``MUSCLE_TIMECONST``.  Each muscle's length range is its hinge's range
  times its gear, set explicitly (``muscle_lengthrange``).  At zero action the muscles are slack
  (no force at the rest pose): only the springs (``stiffness``) hold the body up.
  With a stretch reflex (``muscle_reflex_kp`` > 0) the action is instead a target angle, ``ctrl * (hinge
  limit)`` as ``pd_target``'s, and the reflex drives each pair with a = clip(kp (target - angle) - kv angular
  velocity, -1, 1) in place of the action (``reflex_drive``), once a control step, as a spinal loop reads the
  spindles with a delay.  The muscles still only pull, lag their control and follow their force-length-velocity
  curves.  That delay wants more damping than a servo does (docs/DECISIONS.md, D18; preset ``muscle``).

Peak torque of a part (N m) = T * A / ``ref_area``, with A its cross-section (m^2):
T is the torque multiplier of the seed and ``ref_area`` (0.05 m^2 by default) makes
T the peak torque of a part of that cross-section.  The default leg (r = 8 cm,
A = 0.020 m^2) gets 0.40 T: 50, 100 and 200 N m at the seed's T = 125, 250, 500.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from ..config import ConfigError, need
from .genome import Genome
from .geometry import round_cone_faces, round_cone_vertices
from .plan import BodyPlan, get_plan

ACTUATIONS = ("joint_motor", "limb_torque", "pd_target", "muscle")
MUSCLE_GEARS = (-1.0, 1.0)  #: muscle mode, per hinge: the agonist's gear, then the antagonist's
#: muscle mode: activation and deactivation time constants (s).  MuJoCo's defaults (0.01, 0.04) are for
#: 2 ms steps; at the arena's 10 ms the explicit activation update overshoots to twice the control
#: (act 2.0 after one step at ctrl 1).  Twice them keeps its 1:4 ratio and makes every update monotone
#: (dt / tau <= 1): activation never leaves [0, 1].
MUSCLE_TIMECONST = (0.02, 0.08)
#: a folded part (``Placement.folded``): its mass (kg; MuJoCo needs a body with joints to have some), and the
#: half-width (rad) of the range its hinges are locked in (MuJoCo refuses a range of zero width)
FOLDED_MASS = 1e-3
FOLDED_CONAFFINITY = 1 << 7  #: a folded geom's conaffinity: a bit no geom's contype has (theirs: 0 or 1)
FOLDED_RANGE_RAD = 1e-6
ROOT_JOINT = "root"
TRACK_CAMERA = "track"
SIDE_CAMERA = "side"


@dataclass(frozen=True)
class BodyConfig:
    """How a genome becomes a creature (everything but the genome itself); run config section ``body``."""

    #: the body plan: a name in body/plans/ ('quadruped') or module:attribute of a BodyPlan outside the package
    plan: str = "quadruped"
    #: 'joint_motor', 'limb_torque', 'pd_target' or 'muscle' (an antagonist pair of pulling MuJoCo muscles per
    #: hinge, strength T * A / ref_area; the module docstring says how each one reads its action)
    actuation: str = "joint_motor"
    torque_multiplier: float = 250.0  #: the seed's T (N m per ref_area of cross-section)
    ref_area: float = 0.05  #: m^2; a part of this cross-section gets peak torque T
    density: float = 1000.0  #: kg/m^3, water: bodies are near neutrally buoyant, as animals are
    armature: float = 0.1  #: kg m^2 on every hinge; 0.02 blew up at dt 0.01, 0.1 held
    damping: float = 1.0  #: N m s/rad on every hinge
    stiffness: float = 0.0  #: passive spring to the rest pose, N m/rad per ref_area of cross-section
    pd_kp: float = 2000.0  #: pd_target only: servo stiffness, N m/rad per ref_area of cross-section
    pd_kv: float = 20.0  #: pd_target only: servo damping, N m s/rad per ref_area of cross-section
    #: muscle only: each muscle's control at zero action, in [0, 1) (0: slack at rest; see the module docstring)
    muscle_tone: float = 0.0
    #: muscle only: the stretch reflex's drive per rad of a hinge's error, >= 0 (0: no reflex, the action drives each
    #: pair directly; > 0: the action is a target angle, as pd_target's; see the module docstring)
    muscle_reflex_kp: float = 0.0
    #: muscle only: the stretch reflex's drive per rad/s of a hinge's velocity, >= 0 (needs muscle_reflex_kp > 0)
    muscle_reflex_kv: float = 0.0
    #: tapered limbs: a capsule's two ends scale apart, the same genes meaning radius r0 sx at the part's joint
    #: end and r0 sz at its far end (false: r0 sqrt(sx sz) at both; sx == sz is the same body either way); the
    #: capsule becomes the convex hull of its two end spheres, a mesh geom (docs/SYSTEM.md, "Tapered limbs")
    tapered: bool = False

    def __post_init__(self) -> None:
        self.validate()

    def validate(self, key: str = "body") -> None:
        """ConfigError (a ValueError) naming ``key.field`` for a value the builder cannot use."""
        need(isinstance(self.plan, str), f"{key}.plan", self.plan, "must be a plan's name")
        try:
            get_plan(self.plan)
        except KeyError as e:
            raise ConfigError(f"{key}.plan={self.plan!r}: {e.args[0]}") from None
        need(self.actuation in ACTUATIONS, f"{key}.actuation", self.actuation, f"must be one of {list(ACTUATIONS)}")
        need(isinstance(self.tapered, bool), f"{key}.tapered", self.tapered, "must be true or false")
        if self.tapered:
            try:
                get_plan(self.plan).variant(True)
            except ValueError as e:
                raise ConfigError(f"{key}.tapered=True: {e}") from None
        for name in ("torque_multiplier", "ref_area", "density", "armature", "damping", "stiffness", "pd_kp", "pd_kv"):
            v = getattr(self, name)
            strict = name in ("torque_multiplier", "ref_area", "density")
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or not (
                    v > 0 if strict else v >= 0):
                raise ConfigError(f"{key}.{name}={v!r}: must be a finite number {'>' if strict else '>='} 0")
        t = self.muscle_tone
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not 0.0 <= t < 1.0:
            raise ConfigError(f"{key}.muscle_tone={t!r}: must be a number in [0, 1)")
        for name in ("muscle_reflex_kp", "muscle_reflex_kv"):
            g = getattr(self, name)
            if isinstance(g, bool) or not isinstance(g, (int, float)) or not math.isfinite(g) or g < 0:
                raise ConfigError(f"{key}.{name}={g!r}: must be a finite number >= 0")
        need(self.muscle_reflex_kv == 0 or self.muscle_reflex_kp > 0, f"{key}.muscle_reflex_kv", self.muscle_reflex_kv,
             "needs muscle_reflex_kp > 0 (a reflex without a target)")
        for name in ("muscle_tone", "muscle_reflex_kp"):  # set for a body without muscles: a mistake, not a no-op
            need(getattr(self, name) == 0 or self.actuation == "muscle", f"{key}.{name}", getattr(self, name),
                 f"muscle bodies only (body.actuation is {self.actuation!r})")

    def body_plan(self) -> BodyPlan:
        """The plan of ``plan``, its tapered variant if ``tapered``: the plan of this config's genomes."""
        return get_plan(self.plan).variant(self.tapered)


#: one triangulation for every tapered part's points (a fixed mjData layout across genomes)
ROUND_CONE_FACES = round_cone_faces().ravel()


def geom_name(part: str) -> str:
    return f"{part}_geom"


def mesh_name(part: str) -> str:
    """A tapered part's mesh."""
    return f"{part}_mesh"


def peak_torques(genome: Genome, cfg: BodyConfig) -> dict[str, float]:
    """Peak torque (N m) of every actuated part: T * A / ref_area."""
    plan = genome.plan
    caps = plan.capsules(genome.scales)
    return {p: cfg.torque_multiplier * caps[plan.part_section[p]].area / cfg.ref_area for p in plan.actuated_parts}


def muscle_lengthrange(joint_range_rad, gear: float) -> list[float]:
    """The length range of a muscle on a hinge of ``joint_range_rad`` (lo, hi): its length is gear * angle."""
    a, b = gear * joint_range_rad[0], gear * joint_range_rad[1]
    return [min(a, b), max(a, b)]


def muscle_controls(action: np.ndarray, tone: float = 0.0) -> np.ndarray:
    """The muscle mode's controls (..., 2 nu) for actions (..., nu) in [-1, 1]: per hinge (max(a, 0), max(-a, 0)),
    agonist then antagonist, each as tone + (1 - tone) of it.  The reference for the batch's compiled step
    (``sim.batch``), and for callers that drive a muscle model's ``MjData`` themselves."""
    a = np.asarray(action, dtype=np.float64)
    out = np.empty(a.shape[:-1] + (2 * a.shape[-1],))
    out[..., 0::2] = tone + (1.0 - tone) * np.maximum(a, 0.0)
    out[..., 1::2] = tone + (1.0 - tone) * np.maximum(-a, 0.0)
    return out


def reflex_drive(action: np.ndarray, angle: np.ndarray, velocity: np.ndarray, limit: np.ndarray,
                 kp: float, kv: float) -> np.ndarray:
    """The stretch reflex's drive (..., nu) in [-1, 1] for target actions (..., nu) in [-1, 1]: clip(kp (action *
    limit - angle) - kv velocity, -1, 1) (``muscle_reflex_kp``, ``muscle_reflex_kv``).  What ``muscle_controls``
    then splits into pairs; the reference for the batch's compiled step."""
    return np.clip(kp * (np.asarray(action) * limit - angle) - kv * np.asarray(velocity), -1.0, 1.0)


def actuator_names(plan: BodyPlan, actuation: str) -> list[str]:
    """The model's actuator names in order: one per action (``<joint>_act``), or for 'muscle' two per action."""
    joints = [j for p in plan.actuated_parts for j in plan.joint_names(p)]
    if actuation == "muscle":
        return [f"{j}_{side}" for j in joints for side in ("agonist", "antagonist")]
    return [f"{j}_act" for j in joints]


def add_creature(spec: mujoco.MjSpec, cfg: BodyConfig, plan: BodyPlan) -> None:
    """Add a creature of ``plan`` to ``spec``'s world body, with every element the genome does not change;
    ``set_genome`` fills in the rest (part positions, capsule sizes, joint stiffness, actuator gears).

    ``cfg.tapered`` must be ``plan.tapered`` (ValueError otherwise: the genome would say one shape, the config
    another)."""
    if plan.tapered != cfg.tapered:
        raise ValueError(f"body.tapered={cfg.tapered} but the genomes' plan is {'' if plan.tapered else 'not '}tapered")
    bodies: dict[str, mujoco.MjsBody] = {}
    for part in plan.parts:
        parent = plan.parent.get(part)
        if parent is None:
            body = spec.worldbody.add_body(name=part)
            body.add_freejoint(name=ROOT_JOINT)
            body.add_camera(name=TRACK_CAMERA, mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
                            pos=[-1.5, -5.0, 1.8], xyaxes=[1, -0.3, 0, 0.1, 0.3, 1])
            body.add_camera(name=SIDE_CAMERA, mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
                            pos=[0.3, -4.2, 0.4], xyaxes=[1, 0, 0, 0, 0.1, 1])
        else:
            body = bodies[parent].add_body(name=part)
            for axis, jname, rng in zip(np.eye(3), plan.joint_names(part), plan.joint_range_deg[part]):
                body.add_joint(name=jname, type=mujoco.mjtJoint.mjJNT_HINGE, axis=axis,
                               range=np.radians(rng), limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                               armature=cfg.armature, damping=cfg.damping)
        if plan.tapered:  # the mesh itself is added by set_genome
            body.add_geom(name=geom_name(part), type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh_name(part),
                          density=cfg.density, rgba=plan.colors[part], condim=3)
        else:
            body.add_geom(name=geom_name(part), type=mujoco.mjtGeom.mjGEOM_CAPSULE, density=cfg.density,
                          rgba=plan.colors[part],
                          condim=3)
        body.add_site(name=f"{part}_site")
        bodies[part] = body

    for part in plan.actuated_parts:
        for k, (jname, rng) in enumerate(zip(plan.joint_names(part), plan.joint_range_deg[part])):
            if cfg.actuation == "muscle":
                for side, gear in zip(("agonist", "antagonist"), MUSCLE_GEARS):
                    act = spec.add_actuator(name=f"{jname}_{side}", trntype=mujoco.mjtTrn.mjTRN_JOINT, target=jname,
                                            ctrlrange=[0, 1], ctrllimited=mujoco.mjtLimited.mjLIMITED_TRUE)
                    act.set_to_muscle(timeconst=list(MUSCLE_TIMECONST), tausmooth=0.0)
                    act.gear = [gear, 0, 0, 0, 0, 0]
                    # Explicit, so compiling never runs MuJoCo's simulated length-range search (per actuator,
                    # per genome) and an exported MJCF loads with the same ranges.
                    act.lengthrange = muscle_lengthrange(np.radians(rng), gear)
                continue
            act = spec.add_actuator(name=f"{jname}_act", ctrlrange=[-1, 1], ctrllimited=mujoco.mjtLimited.mjLIMITED_TRUE)
            if cfg.actuation in ("joint_motor", "pd_target"):
                act.trntype = mujoco.mjtTrn.mjTRN_JOINT
                act.target = jname
                if cfg.actuation == "pd_target":  # force = gain * ctrl + bias1 * q + bias2 * qdot
                    act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
                    act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            else:
                act.trntype = mujoco.mjtTrn.mjTRN_SITE
                act.target = f"{part}_site"


def set_genome(spec: mujoco.MjSpec, genome: Genome, cfg: BodyConfig) -> None:
    """Write every genome-dependent attribute of an ``add_creature`` spec (all of them, so a spec can be reused)."""
    plan = genome.plan
    pl = plan.placement(genome.scales)
    caps = plan.capsules(genome.scales)
    torques = peak_torques(genome, cfg)
    if not pl.folded <= set(plan.foldable):
        raise ValueError(f"body plan '{plan.name}' folds {sorted(pl.folded - set(plan.foldable))}, not in its foldable")
    if plan.tapered:  # fresh meshes each time: a compiled mesh keeps its hull's faces, which new points would not fit
        for part in plan.parts:
            old = spec.mesh(mesh_name(part))
            if old is not None:
                spec.delete(old)
        for part in plan.parts:
            mesh = spec.add_mesh(name=mesh_name(part))
            mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_CONVEX
    for part in plan.parts:
        parent = plan.parent.get(part)
        origin = pl.origin[part]
        spec.body(part).pos = origin if parent is None else origin - pl.origin[parent]
        if parent is not None:
            stiffness = [cfg.stiffness * caps[plan.part_section[part]].area / cfg.ref_area, 0, 0]
            for jname in plan.joint_names(part):
                spec.joint(jname).stiffness = stiffness
        a, b = (np.asarray(x) - origin for x in pl.fromto[part])
        if plan.tapered:
            mesh = spec.mesh(mesh_name(part))
            mesh.uservert = round_cone_vertices(a, b, pl.radius[part], pl.far_radius[part]).ravel()
            mesh.userface = ROUND_CONE_FACES
        else:
            geom = spec.geom(geom_name(part))
            geom.fromto = np.concatenate([a, b])
            geom.size = [pl.radius[part], 0, 0]
        spec.site(f"{part}_site").pos = (a + b) / 2
        if part in plan.foldable:
            _set_folded(spec, plan, part, part in pl.folded)
    for part in plan.actuated_parts:
        size = caps[plan.part_section[part]].area / cfg.ref_area
        for k, (jname, (_, hi)) in enumerate(zip(plan.joint_names(part), plan.joint_range_deg[part])):
            if cfg.actuation == "muscle":  # peak active force F0 (gainprm and biasprm both hold the muscle's numbers)
                for side, gear in zip(("agonist", "antagonist"), MUSCLE_GEARS):
                    act = spec.actuator(f"{jname}_{side}")
                    act.gainprm[2] = act.biasprm[2] = torques[part]
                    if part in plan.foldable:  # a folded part's muscles pull on nothing
                        act.gear = [0.0 if part in pl.folded else gear, 0, 0, 0, 0, 0]
                continue
            act = spec.actuator(f"{jname}_act")
            g = np.zeros(6)
            if cfg.actuation == "pd_target":  # target angle ctrl * hi (rad), torque within +-peak
                kp, kv = cfg.pd_kp * size, cfg.pd_kv * size
                g[0] = 1.0
                act.gainprm[0] = kp * math.radians(hi)
                act.biasprm[0:3] = [0.0, -kp, -kv]
                act.forcerange = [-torques[part], torques[part]]
            else:
                g[0 if cfg.actuation == "joint_motor" else 3 + k] = torques[part]
            act.gear = np.zeros(6) if part in pl.folded else g


def _set_folded(spec: mujoco.MjSpec, plan: BodyPlan, part: str, folded: bool) -> None:
    """A foldable part as this genome has it: folded (no contact, invisible, ``FOLDED_MASS``, hinges locked within
    +-``FOLDED_RANGE_RAD`` without springs), or as ``add_creature`` made it (the plan's colour, mass from density,
    its limits)."""
    geom = spec.geom(geom_name(part))
    # contype 0 and an affinity bit no geom's contype has: no contact, yet the geom stays in its body's bounding
    # volume tree (MuJoCo leaves geoms of contype and conaffinity 0 out of it, which would change mjData's size)
    geom.contype, geom.conaffinity = (0, FOLDED_CONAFFINITY) if folded else (1, 1)
    geom.mass = FOLDED_MASS if folded else math.nan  # NaN: from the density
    geom.rgba = [*plan.colors[part][:3], 0.0] if folded else plan.colors[part]
    for jname, rng in zip(plan.joint_names(part), plan.joint_range_deg.get(part, ())):
        spec.joint(jname).range = [-FOLDED_RANGE_RAD, FOLDED_RANGE_RAD] if folded else np.radians(rng)
        if folded:  # no spring: the limit locks the hinge, and a section-sized spring on a 1 g part (inertia: the
            # armature alone) is an explicit oscillator past its stable step, sqrt(k / armature) dt > 2: it diverged
            spec.joint(jname).stiffness = [0.0, 0.0, 0.0]


def total_mass(model: mujoco.MjModel, plan: BodyPlan | None = None) -> float:
    """Mass (kg) of the creature (the plan's parts; default the quadruped's): not the world or the goal marker."""
    plan = plan if plan is not None else get_plan("quadruped")
    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, p) for p in plan.parts]
    return float(model.body_mass[ids].sum())
