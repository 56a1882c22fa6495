"""towsim's dynamic mode against MoorDyn v2, the explicit lumped-mass peer, on the peer case of
moordyn_peer.py (docs/dynamic-model.md, "Against MoorDyn"): a bare cylindrical cable to a point
body, both codes started from towsim's settled straight-tow nodes and their velocities. 20 s of
straight tow at 15 kn, then a starboard turn at 1 deg/s, entered at 20 s and run to a steady turn
at 200 s; every 0.2 s output compared.

Tolerances, from what the comparison measures (towsim's implicit default at 0.1 s, MoorDyn's RK2
at 1 ms with the fairlead prescribed every 0.1 s): in the straight tow the body's depth and trail
agree within 1.2 micrometres and the tow-point tension within 5e-7; in the turn, depth, trail and
cross-trail within 0.15 mm (most of it MoorDyn's fairlead moved along chords of the circle: half
as much at a 0.05 s coupling step), the heading difference within 7e-5 deg and the tension within
0.02 %. The tolerances are five to twenty times that: 0.01 mm and 1e-5 straight; a millimetre, 0.001 deg
and 0.1 % in the turn."""

import math

import numpy as np
import pytest

from moordyn_peer import SPEED, STEP, TURN_RATE, run_both

TURN_START = 20.0  # s
DURATION = 200.0  # s
STRAIGHT_POSITION_TOLERANCE = 1e-5  # m
STRAIGHT_TENSION_TOLERANCE = 1e-5  # relative
POSITION_TOLERANCE = 1e-3  # m
HEADING_TOLERANCE = math.radians(1e-3)  # rad
TENSION_TOLERANCE = 1e-3  # relative
DEPTH, TRAIL, CROSS_TRAIL, HEADING_DIFFERENCE, TENSION = range(5)


@pytest.fixture(scope="module")
def runs(fmi3_fmu_path):
    ours, theirs, _ = run_both(fmi3_fmu_path, TURN_START, DURATION)
    times = STEP * np.arange(1, len(ours) + 1)
    return times, ours, theirs


def assert_positions_agree(ours, theirs, where, tolerance=POSITION_TOLERANCE):
    for column, name in [(DEPTH, "depth"), (TRAIL, "trail"), (CROSS_TRAIL, "cross-trail")]:
        worst = np.abs(ours[:, column] - theirs[:, column]).max()
        assert worst < tolerance, f"{where}: body {name} differs by {worst * 1e3:.4f} mm"


def assert_tension_agrees(ours, theirs, where, tolerance=TENSION_TOLERANCE):
    worst = np.abs(ours[:, TENSION] / theirs[:, TENSION] - 1.0).max()
    assert worst < tolerance, f"{where}: tow-point tension differs by {worst:.2e} of it"


def body_path_radius(outputs):
    """Radius of the body's path about the ship's turn centre [m]: the tow point is on the circle
    of radius U/r (no drift, tow point at the centre of gravity), the body trail aft and
    cross-trail to starboard (inside) of it."""
    radius = SPEED / TURN_RATE
    return np.hypot(radius - outputs[..., CROSS_TRAIL], outputs[..., TRAIL])


def test_straight_tow_from_the_same_nodes_stays_on_the_same_depth_and_trail(runs):
    times, ours, theirs = runs
    straight = times <= TURN_START
    assert_positions_agree(ours[straight], theirs[straight], "straight tow", STRAIGHT_POSITION_TOLERANCE)
    assert_tension_agrees(ours[straight], theirs[straight], "straight tow", STRAIGHT_TENSION_TOLERANCE)
    # The body 52 m down and 148 m aft (a real tow, not a hanging line), in both codes.
    assert 50.0 < theirs[straight][-1, DEPTH] < 55.0 and 145.0 < theirs[straight][-1, TRAIL] < 150.0


def test_turn_entry_follows_the_same_track_at_every_output(runs):
    times, ours, theirs = runs
    entry = (times > TURN_START) & (times <= TURN_START + 60.0)
    assert_positions_agree(ours[entry], theirs[entry], "turn entry")
    worst = np.abs(ours[entry, HEADING_DIFFERENCE] - theirs[entry, HEADING_DIFFERENCE]).max()
    assert worst < HEADING_TOLERANCE, f"heading difference differs by {math.degrees(worst)} deg"
    assert_tension_agrees(ours[entry], theirs[entry], "turn entry")
    # A transient worth comparing: the body swings 36 m inside and its heading lags by 19 deg.
    assert theirs[entry][-1, CROSS_TRAIL] > 30.0
    assert math.degrees(theirs[entry][-1, HEADING_DIFFERENCE]) > 15.0


def test_steady_turn_has_the_same_body_path_radius_depth_and_heading(runs):
    times, ours, theirs = runs
    last = times > DURATION - 20.0
    for outputs in (ours, theirs):
        # Settled: the last 20 s move the body by under a millimetre.
        assert np.ptp(outputs[last, :HEADING_DIFFERENCE], axis=0).max() < 1e-3
    assert abs(body_path_radius(ours[-1]) - body_path_radius(theirs[-1])) < POSITION_TOLERANCE
    assert abs(ours[-1, DEPTH] - theirs[-1, DEPTH]) < POSITION_TOLERANCE
    assert abs(ours[-1, HEADING_DIFFERENCE] - theirs[-1, HEADING_DIFFERENCE]) < HEADING_TOLERANCE
    assert_tension_agrees(ours[-1:], theirs[-1:], "steady turn")
    # The body runs inside the ship's tow point (442 m), on a circle of its own (430 m).
    assert 420.0 < body_path_radius(theirs[-1]) < 440.0
