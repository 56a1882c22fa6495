"""Ship maneuvers as the FMU's inputs over time.

A kinematic maneuver (straight, turn, zigzag, williamson) is a yaw-rate schedule: constant
rates over time intervals, the heading integrated exactly from it, the speed and the cable
payed out constant. The FMU takes its turn rate from `ship.yawRate` for these. A csv maneuver is
a recorded table, interpolated linearly at the step times."""

import math
from dataclasses import dataclass, field

import numpy as np

# Inputs the FMU takes from a maneuver, in the order `inputs_at` returns them.
INPUTS = ("ship.speed", "ship.heading", "ship.yawRate", "cablePayedOut")

WILLIAMSON_FIRST_TURN = math.radians(60.0)  # rad, to starboard
WILLIAMSON_SECOND_TURN = math.radians(240.0)  # rad, to port: the reciprocal heading


@dataclass(frozen=True)
class Maneuver:
    """One maneuver at one condition (speed, cable payed out, turn rate), SI."""

    kind: str
    duration: float  # s
    speed: float  # m/s
    cable_payed_out: float  # m
    heading: float = 0.0  # rad, at t = 0
    # Kinematic kinds: (start [s], end [s], yaw rate [rad/s]) intervals, positive to starboard.
    segments: tuple = ()
    # csv kind: column name -> values at `table_times` (SI), and whether it gives the yaw rate.
    table_times: tuple = ()
    table: dict = field(default_factory=dict)

    @property
    def turn_rate_from_yaw_rate(self) -> bool:
        return self.kind != "csv" or "ship.yawRate" in self.table

    def inputs_at(self, times: np.ndarray) -> dict:
        """Each input of `INPUTS` at `times` [s] (SI)."""
        if self.kind == "csv":
            return self._table_inputs(times)
        yaw_rate = np.zeros_like(times)
        heading = np.full_like(times, self.heading)
        for start, end, rate in self.segments:
            inside = (times >= start) & (times < end)
            yaw_rate[inside] = rate
            heading += rate * (np.clip(times, start, end) - start)
        return {
            "ship.speed": np.full_like(times, self.speed),
            "ship.heading": heading,
            "ship.yawRate": yaw_rate,
            "cablePayedOut": np.full_like(times, self.cable_payed_out),
        }

    def _table_inputs(self, times: np.ndarray) -> dict:
        recorded = np.asarray(self.table_times)

        def column(name, constant):
            if name in self.table:
                return np.interp(times, recorded, np.asarray(self.table[name]))
            return np.full_like(times, constant)

        yaw_rate = column("ship.yawRate", 0.0)
        if "ship.heading" in self.table:
            heading = column("ship.heading", 0.0)
        else:
            # The heading from the recorded yaw rate, by the trapezoidal rule on the table.
            rates = np.asarray(self.table["ship.yawRate"])
            steps = np.diff(recorded) * 0.5 * (rates[1:] + rates[:-1])
            heading = np.interp(times, recorded, self.heading + np.concatenate([[0.0], np.cumsum(steps)]))
        return {
            "ship.speed": column("ship.speed", self.speed),
            "ship.heading": heading,
            "ship.yawRate": yaw_rate,
            "cablePayedOut": column("cablePayedOut", self.cable_payed_out),
        }


def straight_segments(**_) -> tuple:
    return ()


def turn_segments(start, duration, turn_rate, **_) -> tuple:
    """A steady turn at `turn_rate` from `start` to the end."""
    return ((start, duration, turn_rate),)


def zigzag_segments(start, duration, turn_rate, speed, heading_change, length, **_) -> tuple:
    """From `start`: turn to starboard through half of `heading_change`, then alternately to port
    and starboard through all of it, with `length` of straight track after each turn."""
    segments = []
    rate = abs(turn_rate)
    hold = length / speed if speed > 0.0 else 0.0
    time, sign, change = start, 1.0 if turn_rate >= 0.0 else -1.0, heading_change / 2.0
    while time < duration:
        turn_time = change / rate
        segments.append((time, min(time + turn_time, duration), sign * rate))
        time += turn_time + hold
        sign, change = -sign, heading_change
    return tuple(segments)


def williamson_segments(start, duration, turn_rate, **_) -> tuple:
    """The Williamson turn from `start`: 60 deg to one side at `turn_rate`, then 240 deg to the
    other, onto the reciprocal heading, straight after."""
    rate = abs(turn_rate)
    sign = 1.0 if turn_rate >= 0.0 else -1.0
    first_end = start + WILLIAMSON_FIRST_TURN / rate
    second_end = first_end + WILLIAMSON_SECOND_TURN / rate
    return (
        (start, min(first_end, duration), sign * rate),
        (first_end, min(second_end, duration), -sign * rate),
    )


SEGMENTS = {
    "straight": straight_segments,
    "turn": turn_segments,
    "zigzag": zigzag_segments,
    "williamson": williamson_segments,
}
