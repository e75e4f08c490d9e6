"""Stitching library maneuvers into a mission segment (thesis §3.6).

Boundaries must agree in radius, angle (when the later maneuver fixes its
``start_angle``), height, frequency, heading (nadir on the orbit) and heading
rate (zero); at rest (Ω = 0 and no thrust) the heading is free, since the
spacecraft may turn in place.
"""

from __future__ import annotations

import numpy as np

from repro.ch3_proxops.maneuver import Maneuver, ManeuverSample

#: Relative tolerance of a boundary match (of the orbit radius, or of the larger frequency).
MATCH_RTOL = 1e-9


class Segment(Maneuver):
    """Maneuvers flown back to back; ``sample(t)`` with t from the segment's start."""

    name = "segment"

    def __init__(self, maneuvers, offsets, start_angle, start_height):
        self.maneuvers = list(maneuvers)
        self.durations = np.array([m.duration for m in self.maneuvers])
        self.start_times = np.concatenate([[0.0], np.cumsum(self.durations)[:-1]])
        self.duration = float(self.durations.sum())
        self.angle_offsets = np.asarray(offsets, dtype=float)
        self.start_angle = start_angle
        self.start_height = start_height
        self.radius_start = self.maneuvers[0].radius_start
        self.radius_end = self.maneuvers[-1].radius_end
        self.omega_start = self.maneuvers[0].omega_start
        self.omega_end = self.maneuvers[-1].omega_end

    def maneuver_index(self, t) -> np.ndarray:
        """Index of the maneuver flown at each time ``t`` (s)."""
        t = self._check_times(t)
        return np.clip(np.searchsorted(self.start_times, t, side="right") - 1, 0, len(self.maneuvers) - 1)

    def sample(self, t) -> ManeuverSample:
        t = self._check_times(t)
        idx = self.maneuver_index(t)
        out = {name: np.empty_like(t) for name in ManeuverSample.__dataclass_fields__}
        for k, m in enumerate(self.maneuvers):
            sel = idx == k
            if not sel.any():
                continue
            local = np.clip(t[sel] - self.start_times[k], 0.0, m.duration)
            s = m.sample(local).as_dict()
            s["time"] = t[sel]
            # each maneuver's angle is relative to its own start; the segment's is cumulative
            s["angle"] = s["angle"] - (m.start_angle or 0.0) + self.angle_offsets[k]
            for name, values in s.items():
                out[name][sel] = values
        return ManeuverSample(**out)

    @property
    def total_angle(self) -> float:
        return float(self.angle_offsets[-1] + self.maneuvers[-1].total_angle - (self.start_angle or 0.0))


def _label(k, m):
    return f"maneuver {k} ({m.name})"


def _check_boundary(k, prev, nxt, prev_end: ManeuverSample, next_start: ManeuverSample, end_angle) -> None:
    where = f"{_label(k, prev)} -> {_label(k + 1, nxt)}"
    scale_r = max(prev_end.radius[0], next_start.radius[0])
    scale_w = max(abs(prev_end.omega[0]), abs(next_start.omega[0]), 1e-300)
    # the relative mismatch beside the two values: a miss just above MATCH_RTOL prints two equal-looking numbers
    for quantity, unit, a, b, scale in (("radius", "m", prev_end.radius[0], next_start.radius[0], scale_r),
                                        ("height", "m", prev_end.height[0], next_start.height[0], scale_r),
                                        ("frequency (omega)", "rad/s", prev_end.omega[0], next_start.omega[0], scale_w)):
        if abs(a - b) > MATCH_RTOL * scale:
            of = "frequency" if unit == "rad/s" else "radius"  # heights are matched on the radius' scale
            raise ValueError(f"cannot stitch {where}: {quantity} {a:.9g} {unit} != {b:.9g} {unit} (they differ by "
                             f"{abs(a - b) / scale:.2g} of the larger {of}, more than {MATCH_RTOL:g})")
    if nxt.start_angle is not None:
        diff = np.angle(np.exp(1j * (nxt.start_angle - end_angle)))
        if abs(diff) > MATCH_RTOL * 2 * np.pi:
            raise ValueError(f"cannot stitch {where}: angle {end_angle:.9g} rad != start_angle {nxt.start_angle:.9g} rad")
    at_rest = prev_end.omega[0] == 0.0 and next_start.omega[0] == 0.0
    if not at_rest:
        for label, s in (("end of " + _label(k, prev), prev_end), ("start of " + _label(k + 1, nxt), next_start)):
            if abs(s.heading[0]) > 1e-9:
                raise ValueError(f"cannot stitch {where}: heading at the {label} is {s.heading[0]:.3g} rad, not nadir")
    for label, s in (("end of " + _label(k, prev), prev_end), ("start of " + _label(k + 1, nxt), next_start)):
        if abs(s.heading_rate[0]) > 1e-9 * max(scale_w, 1e-3):
            raise ValueError(f"cannot stitch {where}: heading rate at the {label} is {s.heading_rate[0]:.3g} rad/s, not zero")


def stitch(maneuvers) -> Segment:
    """Fly ``maneuvers`` back to back, checking every boundary.

    Parameters
    ----------
    maneuvers : sequence of Maneuver
        At least one; segments may be nested.

    Returns
    -------
    Segment
        ``duration`` (s) and ``sample(t)`` over the whole segment; the angle is
        measured from the first maneuver's start (plus its ``start_angle``).

    Raises
    ------
    ValueError
        If ``maneuvers`` is empty, or a boundary mismatch, naming the two
        maneuvers and the quantity (radius, height, frequency, angle, heading,
        heading rate).
    TypeError
        If ``maneuvers`` is a single maneuver or not a sequence, or holds
        something that is not a Maneuver.
    """
    if isinstance(maneuvers, Maneuver) or not hasattr(maneuvers, "__iter__"):
        raise TypeError(f"maneuvers must be a sequence of Maneuver, got {type(maneuvers).__name__}")
    maneuvers = list(maneuvers)
    if not maneuvers:
        raise ValueError("maneuvers must hold at least one maneuver")
    for k, m in enumerate(maneuvers):
        if not isinstance(m, Maneuver):
            raise TypeError(f"maneuvers[{k}] must be a Maneuver, got {type(m).__name__}")
    start_angle = maneuvers[0].start_angle
    offsets = [start_angle or 0.0]
    for k in range(len(maneuvers) - 1):
        prev, nxt = maneuvers[k], maneuvers[k + 1]
        end_angle = offsets[-1] + prev.total_angle
        _check_boundary(k, prev, nxt, prev.sample([prev.duration]), nxt.sample([0.0]), end_angle)
        offsets.append(end_angle)
    return Segment(maneuvers, offsets, start_angle, maneuvers[0].start_height)
