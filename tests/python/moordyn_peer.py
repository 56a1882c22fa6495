"""The MoorDyn peer case (docs/dynamic-model.md, "Against MoorDyn"): one bare cylindrical cable from
the ship's tow point to a point body, in still water, modelled alike in towsim's dynamic mode (the
packaged FMI 3.0 FMU, whose `cable.shape` output gives the nodes) and in MoorDyn v2 (its
Python wrapper, `moordyn`): a line from a prescribed-motion ("Coupled") point to a free point.

The ship's tow point runs north at 15 kn, then turns to starboard on a circle at 1 deg/s. Both codes
start from towsim's settled straight-tow nodes and their velocities. The test
(test_moordyn_peer.py) and the benchmark (bench_moordyn_peer.py) share this module.

Axes: towsim's earth axes (x north, y east, z down) throughout; MoorDyn's are (x north, y west,
z up), the same turned half a turn about north (`to_moordyn`)."""

import contextlib
import math
import os
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from conftest import MODE_DYNAMIC, TURN_RATE_FROM_YAW_RATE

KNOT = 1852.0 / 3600.0
SPEED = 15.0 * KNOT
TURN_RATE = math.radians(1.0)
STEP = 0.2  # communication step of the FMU and the outputs compared [s]
MOORDYN_COUPLING_STEP = 0.1  # the fairlead's motion is prescribed at this step [s]

DENSITY = 1025.0  # kg/m^3
GRAVITY = 9.80665  # m/s^2
SCOPE = 160.0  # m: 40 segments of 4 m (towsim's default cable segment, DynamicOptions)
SEGMENT = 4.0  # m
SEGMENTS = round(SCOPE / SEGMENT)
SHAPE_POINTS_A_SEGMENT = 50
SHAPE_POINTS = SEGMENTS * SHAPE_POINTS_A_SEGMENT + 1
SHAPE_MARGIN = 2
DIAMETER = 0.03  # m
MASS_PER_LENGTH = 4.0  # kg/m
NORMAL_DRAG = 1.2  # on the diameter: towsim normal_drag_coefficient = MoorDyn Cd
TANGENTIAL_DRAG = 0.01  # on pi x diameter: towsim tangential_drag_coefficient = MoorDyn CdAx
ADDED_MASS = 1.0  # normal, on the displaced mass: towsim added_mass_coefficient = MoorDyn Ca
# towsim has no tangential added mass (docs/dynamic-model.md: M = m I + ma (I - t t^T)).
TANGENTIAL_ADDED_MASS = 0.0  # MoorDyn CaAx
# The axial wave speed towsim gives a line without an EA (1700 m/s, DynamicOptions), as an EA
# both codes read: EA = m c^2.
AXIAL_STIFFNESS = MASS_PER_LENGTH * 1700.0**2  # N
# towsim's internal damping: 0.1 of critical for the shortest (two-node) axial mode of a 4 m
# segment, BA = zeta l sqrt(EA m) (src/dynamic/line.rs, Segment::new); MoorDyn's BA is the same
# tension per strain rate (its "-zeta" input computes this very formula).
INTERNAL_DAMPING_RATIO = 0.1
INTERNAL_DAMPING = INTERNAL_DAMPING_RATIO * SEGMENT * math.sqrt(AXIAL_STIFFNESS * MASS_PER_LENGTH)  # N s
BODY_MASS = 2000.0  # kg
BODY_VOLUME = 0.25  # m^3
BODY_DRAG_AREA = 0.2  # m^2: Cd x area, the same in every direction (towsim) = MoorDyn CdA
BODY_ADDED_MASS = 0.5  # on the displaced mass: towsim added_mass_coefficient = MoorDyn Ca
# MoorDyn's explicit RK2 step: at 1 ms the body stays within a few micrometres of its path at
# 0.25 and 0.5 ms (measured on this case); from 1.25 ms on its axial waves grow.
MOORDYN_STEP = 1e-3  # s

SYSTEM_FILE = f"""description = "MoorDyn peer case: a bare cylindrical cable to a point body"

[water]
density = {DENSITY!r}
gravity = {GRAVITY!r}

[ship]
length = 126.3396
towpoint_aft_of_cg = 0.0
drift_model = "none"
drum_to_water = 0.0

[cable]
kind = "cylinder"
name = "bare cable"
length = {SCOPE!r}
diameter = {DIAMETER!r}
mass_per_length = {MASS_PER_LENGTH!r}
normal_drag_coefficient = {NORMAL_DRAG!r}
tangential_drag_coefficient = {TANGENTIAL_DRAG!r}
added_mass_coefficient = {ADDED_MASS!r}
axial_stiffness = {AXIAL_STIFFNESS!r}

[body]
kind = "point"
mass = {BODY_MASS!r}
displaced_volume = {BODY_VOLUME!r}
drag_area = {BODY_DRAG_AREA!r}
added_mass_coefficient = {BODY_ADDED_MASS!r}
"""


def moordyn_input(body_start, step=MOORDYN_STEP):
    """MoorDyn's input file for the case, the free point at `body_start` (MoorDyn axes) [m], its
    time step `step` [s]."""
    x, y, z = (float(c) for c in body_start)
    return f"""--------------------- MoorDyn Input File ------------------------------------
towsim peer case (docs/dynamic-model.md, "Against MoorDyn")
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA     BA/-zeta    EI    Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)    (N-s/-)    (N-m^2) (-)   (-)    (-)     (-)
cable {DIAMETER!r} {MASS_PER_LENGTH!r} {AXIAL_STIFFNESS!r} {INTERNAL_DAMPING!r} 0 {NORMAL_DRAG!r} {ADDED_MASS!r} {TANGENTIAL_DRAG!r} {TANGENTIAL_ADDED_MASS!r}
---------------------- POINTS --------------------------------
ID    Attachment  X       Y     Z      Mass   Volume  CdA    Ca
(#)   (-)         (m)     (m)   (m)    (kg)   (m^3)   (m^2)  (-)
1 Coupled 0 0 0 0 0 0 0
2 Free {x!r} {y!r} {z!r} {BODY_MASS!r} {BODY_VOLUME!r} {BODY_DRAG_AREA!r} {BODY_ADDED_MASS!r}
---------------------- LINES --------------------------------------
ID   LineType  AttachA  AttachB  UnstrLen  NumSegs  Outputs
(#)  (name)    (#)      (#)      (m)       (-)      (-)
1 cable 1 2 {SCOPE!r} {SEGMENTS} -
---------------------- OPTIONS -----------------------------------------
{step!r} dtM
{GRAVITY!r} g
{DENSITY!r} rho
5000 WtrDpth
RK2 tScheme
0 writeLog
1 disableOutTime
------------------------- need this line -------------------------------------
"""


def to_moordyn(p):
    """A point or vector in towsim's earth axes in MoorDyn's (x north, y west, z up)."""
    return np.array([p[0], -p[1], -p[2]])


@dataclass(frozen=True)
class Track:
    """The ship's tow point: north at SPEED from the origin, then from `turn_start` [s] a
    starboard circle at `turn_rate` [rad/s] (towsim integrates the same track exactly, as an arc)."""

    turn_start: float
    turn_rate: float = TURN_RATE

    def heading(self, t):
        return self.turn_rate * max(0.0, t - self.turn_start)

    def position(self, t):
        """Tow point, earth axes [m]."""
        if t <= self.turn_start:
            return np.array([SPEED * t, 0.0, 0.0])
        radius = SPEED / self.turn_rate
        psi = self.heading(t)
        return np.array([SPEED * self.turn_start + radius * math.sin(psi), radius * (1.0 - math.cos(psi)), 0.0])

    def velocity(self, t):
        psi = self.heading(t)
        return SPEED * np.array([math.cos(psi), math.sin(psi), 0.0])

    def yaw_rate(self, t):
        """The yaw rate held over the communication step that starts at `t` [rad/s]."""
        return self.turn_rate if t >= self.turn_start - 1e-9 else 0.0


def relative(track, t, body, body_velocity):
    """depth, trail, cross-trail [m] and heading difference [rad] of a body at `body` moving at
    `body_velocity` (earth axes) behind the tow point of `track` at `t`: the FMU's
    body.depth, body.trail, body.crossTrail and headingDifferenceSymmetric (docs/interface.md
    Sec. 2.4; a point body's heading is its direction of motion)."""
    psi = track.heading(t)
    ahead = np.array([math.cos(psi), math.sin(psi)])
    starboard = np.array([-math.sin(psi), math.cos(psi)])
    d = (body - track.position(t))[:2]
    heading = math.atan2(body_velocity[1], body_velocity[0])
    dh = math.remainder(psi - heading, 2.0 * math.pi)
    return np.array([body[2], -d @ ahead, d @ starboard, dh])


class TowsimRun:
    """towsim's dynamic mode through the packaged FMI 3.0 FMU (the FMI 2.0 FMU's engine, its
    outputs equal to 1e-12, docs/interface.md Sec. 11.5), on the peer case's system file."""

    OUTPUTS = ["body.depth", "body.trail", "body.crossTrail", "headingDifferenceSymmetric", "cable.towpointTension"]

    def __init__(self, fmu_path, directory):
        from fmpy import extract, read_model_description
        from fmpy.fmi3 import FMU3Slave

        system = Path(directory) / "peer-system.toml"
        system.write_text(SYSTEM_FILE)
        model = read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in model.modelVariables}
        self.unzipped = extract(fmu_path)
        self.fmu = FMU3Slave(
            guid=model.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=model.coSimulation.modelIdentifier,
            instanceName="peer",
        )
        self.fmu.instantiate()
        self.fmu.enterConfigurationMode()
        self.fmu.setUInt64([self.vr["cable.shapePoints"]], [SHAPE_POINTS])
        self.fmu.exitConfigurationMode()
        vr = self.vr
        self.fmu.setInt32([vr["mode"], vr["turnRateSource"]], [MODE_DYNAMIC, TURN_RATE_FROM_YAW_RATE])
        self.fmu.setString([vr["systemFile"]], [str(system)])
        self.fmu.setFloat64([vr["ship.speed"], vr["ship.yawRate"], vr["cablePayedOut"]], [SPEED, 0.0, SCOPE])
        started = time.perf_counter()
        self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()
        self.start_seconds = time.perf_counter() - started
        self.time = 0.0

    def nodes(self):
        """The cable's nodes, tow point first, body last, from the tow point in earth axes while
        the ship heads north [m]. The FMU's `cable.shape` (x aft, y starboard, z down)
        resamples the nodes' polyline at equal arc length, so it is read at SHAPE_POINTS_A_SEGMENT
        points a segment: the points well inside a segment lie on its chord, and each inner node
        is where two neighbouring chords meet."""
        shape = np.array(self.fmu.getFloat64([self.vr["cable.shape"]], 3 * SHAPE_POINTS)).reshape(-1, 3)
        shape *= np.array([-1.0, 1.0, 1.0])
        # A node sits within a centimetre of its share of the arc (the strain changes by 0.05 %
        # along the cable); SHAPE_MARGIN points (8 cm apart) keep each chord's points off it.
        chords = []
        for segment in range(SEGMENTS):
            first = shape[segment * SHAPE_POINTS_A_SEGMENT + SHAPE_MARGIN]
            last = shape[(segment + 1) * SHAPE_POINTS_A_SEGMENT - SHAPE_MARGIN]
            chords.append((first, (last - first) / np.linalg.norm(last - first)))
        nodes = [shape[0]]
        for (a, u), (b, w) in zip(chords, chords[1:]):
            # The closest points of the two lines a + s u and b + t w.
            c = u @ w
            d = a - b
            s = (c * (w @ d) - (u @ d)) / (1.0 - c * c)
            nodes.append(a + s * u)
        nodes.append(shape[-1])
        return np.array(nodes)

    def step(self, yaw_rate):
        """One communication step at `yaw_rate` [rad/s]; returns the outputs of OUTPUTS at its end."""
        vr = self.vr
        self.fmu.setFloat64([vr["ship.yawRate"]], [yaw_rate])
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=STEP)
        self.time += STEP
        return np.array(self.fmu.getFloat64([vr[name] for name in self.OUTPUTS]))

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


class MoorDynRun:
    """MoorDyn v2 on the peer case, started from towsim's nodes `nodes` moving at `velocities`
    (earth axes, tow point first, at the origin): its state file (the format MoorDyn's LoadState
    reads: a header, then per instance its rows and columns of positions and velocities) written
    over the one MoorDyn saves after an initialisation without its own initial-condition solve."""

    def __init__(self, nodes, velocities, track, directory, step=MOORDYN_STEP):
        import moordyn

        self.md = moordyn
        self.track = track
        directory = Path(directory)
        velocity = track.velocity(0.0)
        body = to_moordyn(nodes[-1])
        path = directory / "peer.dat"
        path.write_text(moordyn_input(body, step))
        with quiet():
            self.system = moordyn.Create(str(path))
            moordyn.Init_NoIC(self.system, list(to_moordyn(track.position(0.0))), list(to_moordyn(velocity)))
        state = directory / "peer-state.bin"
        moordyn.SaveState(self.system, str(state))
        raw = state.read_bytes()
        header = raw[:9]
        assert header[:7] == b"MoorDyn", header
        words = np.frombuffer(raw[9:], dtype="<u8").copy()
        # [length, instances, (rows, columns, rows x columns reals) per instance]: the coupled
        # point, the free point, the line's inner nodes.
        assert words[0] == len(words) - 1 and words[1] == 3, words[:2]
        reals = words.view("<f8")
        v = to_moordyn(velocity)
        offset = 2
        blocks = []
        for _ in range(3):
            rows, columns = int(words[offset]), int(words[offset + 1])
            assert columns == 6
            blocks.append((offset + 2, rows))
            offset += 2 + rows * columns
        assert offset == len(words)
        (coupled, _), (free, _), (inner, rows) = blocks
        assert rows == SEGMENTS - 1
        # The points in the order of the input file: the free one where it puts it.
        assert np.allclose(reals[free : free + 3], body), reals[free : free + 3]
        reals[coupled : coupled + 6] = np.concatenate([to_moordyn(track.position(0.0)), v])
        reals[free : free + 6] = np.concatenate([body, to_moordyn(velocities[-1])])
        for i in range(rows):
            reals[inner + 6 * i : inner + 6 * i + 6] = np.concatenate(
                [to_moordyn(nodes[i + 1]), to_moordyn(velocities[i + 1])]
            )
        state.write_bytes(header + words.tobytes())
        moordyn.LoadState(self.system, str(state))
        self.point = moordyn.GetPoint(self.system, 2)
        self.line = moordyn.GetLine(self.system, 1)
        self.time = 0.0

    def step(self):
        """One STEP, the fairlead moved along `track` in coupling steps (each with the chord's
        velocity, so that MoorDyn's linear motion within it ends on the track); returns the
        outputs of TowsimRun.OUTPUTS at its end."""
        substeps = round(STEP / MOORDYN_COUPLING_STEP)
        for _ in range(substeps):
            t0, t1 = self.time, self.time + MOORDYN_COUPLING_STEP
            p0, p1 = self.track.position(t0), self.track.position(t1)
            self.md.Step(
                self.system,
                list(to_moordyn(p0)),
                list(to_moordyn((p1 - p0) / MOORDYN_COUPLING_STEP)),
                t0,
                MOORDYN_COUPLING_STEP,
            )
            self.time = t1
        body = to_moordyn(np.array(self.md.GetPointPos(self.point)))
        velocity = to_moordyn(np.array(self.md.GetPointVel(self.point)))
        # The tension of the top segment (the force MoorDyn's Step returns on the coupled point
        # adds the top node's half segment of weight and drag).
        tension = float(np.linalg.norm(self.md.GetLineNodeTen(self.line, 0)))
        return np.append(relative(self.track, self.time, body, velocity), tension)

    def close(self):
        self.md.Close(self.system)


@contextlib.contextmanager
def quiet():
    """Standard output sent to /dev/null at the descriptor: MoorDyn prints its input as it reads
    it, from C++."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
            yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def run_both(fmu_path, turn_start, duration, moordyn_step=MOORDYN_STEP):
    """Both codes over `duration` [s] on the track that turns at `turn_start` [s] (at least one
    STEP in): the outputs (rows of TowsimRun.OUTPUTS) of towsim and of MoorDyn (at `moordyn_step`
    [s]) at every STEP, and each one's seconds of computing the run (towsim's start, its steady
    solve and settling run, apart: "towsim start"). MoorDyn starts from towsim's nodes at time 0
    with their velocities over the first step (the ship's, and what is left of the settling
    run's creep, some 0.3 mm/s)."""
    track = Track(turn_start)
    steps = round(duration / STEP)
    assert turn_start >= STEP
    with tempfile.TemporaryDirectory() as directory:
        towsim = TowsimRun(fmu_path, directory)
        try:
            start = towsim.nodes()
            started = time.perf_counter()
            first = towsim.step(track.yaw_rate(0.0))
            towsim_seconds = time.perf_counter() - started
            velocities = track.velocity(0.0) + (towsim.nodes() - start) / STEP
            started = time.perf_counter()
            ours = np.array([first] + [towsim.step(track.yaw_rate(k * STEP)) for k in range(1, steps)])
            towsim_seconds += time.perf_counter() - started
            start_seconds = towsim.start_seconds
        finally:
            towsim.close()
        peer = MoorDynRun(start, velocities, track, directory, moordyn_step)
        try:
            started = time.perf_counter()
            theirs = np.array([peer.step() for _ in range(steps)])
            moordyn_seconds = time.perf_counter() - started
        finally:
            peer.close()
    return ours, theirs, {"towsim": towsim_seconds, "towsim start": start_seconds, "moordyn": moordyn_seconds}
