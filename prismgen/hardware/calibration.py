"""Per-sensor linear calibration: tension_N = gain * (raw_counts - offset).

- offset: from a tare (mean raw counts with the wire unloaded);
- gain: least squares through the tare point from known loads, or a full line fit
  (offset and gain) when no tare is given.

Stored as YAML in hardware/ (see hardware/tension_calibration.yaml).
"""

from __future__ import annotations

import datetime as _dt
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from prismgen.hardware.errors import HardwareConfigError


@dataclass
class ChannelCalibration:
    offset_counts: float = 0.0
    gain_n_per_count: float = 1.0
    points: list[tuple[float, float]] = field(default_factory=list)  # (load N, counts)
    rms_residual_n: float | None = None
    note: str = ""

    def tension(self, counts: float) -> float:
        return self.gain_n_per_count * (counts - self.offset_counts)

    def counts(self, tension_n: float) -> float:
        return self.offset_counts + tension_n / self.gain_n_per_count


def fit_gain(
    loads_n: Sequence[float], counts: Sequence[float], offset: float
) -> tuple[float, float]:
    """Gain through (offset, 0) by least squares; returns (gain, rms residual N)."""
    if len(loads_n) != len(counts) or not loads_n:
        raise HardwareConfigError("gain fit needs as many loads as count readings, at least one")
    x = [c - offset for c in counts]
    sxx = sum(v * v for v in x)
    if sxx == 0:
        raise HardwareConfigError(
            "gain fit: all readings equal the tare offset; was a load applied?"
        )
    gain = sum(L * v for L, v in zip(loads_n, x, strict=True)) / sxx
    rms = math.sqrt(sum((L - gain * v) ** 2 for L, v in zip(loads_n, x, strict=True)) / len(x))
    return gain, rms


def fit_line(loads_n: Sequence[float], counts: Sequence[float]) -> tuple[float, float, float]:
    """Offset and gain by least squares; returns (offset counts, gain, rms residual N)."""
    n = len(loads_n)
    if n != len(counts) or n < 2:
        raise HardwareConfigError("line fit needs at least two (load, counts) points")
    mc = sum(counts) / n
    mL = sum(loads_n) / n
    scc = sum((c - mc) ** 2 for c in counts)
    if scc == 0:
        raise HardwareConfigError("line fit: all readings are equal")
    gain = sum((c - mc) * (L - mL) for c, L in zip(counts, loads_n, strict=True)) / scc
    if gain == 0:
        raise HardwareConfigError("line fit: the readings do not change with load")
    offset = mc - mL / gain
    rms = math.sqrt(
        sum((L - gain * (c - offset)) ** 2 for c, L in zip(counts, loads_n, strict=True)) / n
    )
    return offset, gain, rms


@dataclass
class Calibration:
    channels: dict[str, ChannelCalibration]
    board_id: int | None = None
    path: Path | None = None
    comment: str = ""

    def tensions(self, raw: Mapping[str, float]) -> dict[str, float]:
        return {
            w: self.channels[w].tension(c) if w in self.channels else float("nan")
            for w, c in raw.items()
        }

    def tare(self, mean_counts: Mapping[str, float]) -> None:
        for w, c in mean_counts.items():
            self.channels.setdefault(w, ChannelCalibration()).offset_counts = float(c)

    def fit(
        self, wire: str, loads_n: Sequence[float], counts: Sequence[float], use_tare: bool = True
    ) -> ChannelCalibration:
        ch = self.channels.setdefault(wire, ChannelCalibration())
        if use_tare:
            ch.gain_n_per_count, ch.rms_residual_n = fit_gain(loads_n, counts, ch.offset_counts)
        else:
            ch.offset_counts, ch.gain_n_per_count, ch.rms_residual_n = fit_line(loads_n, counts)
        ch.points = [(float(L), float(c)) for L, c in zip(loads_n, counts, strict=True)]
        ch.note = f"fitted {_dt.datetime.now().isoformat(timespec='seconds')}"
        return ch

    @classmethod
    def default(cls, wires: Sequence[str]) -> Calibration:
        return cls(
            {w: ChannelCalibration() for w in wires}, comment="uncalibrated (gain 1 N/count)"
        )

    @classmethod
    def load(cls, path: str | Path) -> Calibration:
        path = Path(path)
        try:
            doc = yaml.safe_load(path.read_text()) or {}
        except OSError as exc:
            raise HardwareConfigError(f"{path}: cannot read calibration: {exc.strerror}") from None
        except yaml.YAMLError as exc:
            raise HardwareConfigError(f"{path}: not valid YAML: {exc}") from None
        chans = {}
        for w, d in (doc.get("channels") or {}).items():
            try:
                gain = float(d["gain_n_per_count"])
                offset = float(d["offset_counts"])
            except (KeyError, TypeError, ValueError):
                raise HardwareConfigError(
                    f"{path}: channels.{w} needs numeric offset_counts and gain_n_per_count"
                ) from None
            if gain == 0 or not math.isfinite(gain):
                raise HardwareConfigError(f"{path}: channels.{w}.gain_n_per_count must be non-zero")
            chans[str(w)] = ChannelCalibration(
                offset,
                gain,
                [tuple(p) for p in d.get("points") or []],
                d.get("rms_residual_n"),
                str(d.get("note", "")),
            )
        return cls(chans, doc.get("board_id"), path, str(doc.get("comment", "")))

    def save(self, path: str | Path | None = None) -> Path:
        path = Path(path or self.path)
        doc = {
            "comment": self.comment,
            "board_id": self.board_id,
            "formula": "tension_n = gain_n_per_count * (raw_counts - offset_counts)",
            "channels": {
                w: {
                    "offset_counts": round(c.offset_counts, 3),
                    "gain_n_per_count": c.gain_n_per_count,
                    **(
                        {"rms_residual_n": round(c.rms_residual_n, 4)}
                        if c.rms_residual_n is not None
                        else {}
                    ),
                    **({"points": [[p[0], p[1]] for p in c.points]} if c.points else {}),
                    **({"note": c.note} if c.note else {}),
                }
                for w, c in self.channels.items()
            },
        }
        tmp = path.with_suffix(path.suffix + ".tmp")
        tmp.write_text(yaml.safe_dump(doc, sort_keys=False))
        tmp.replace(path)
        self.path = path
        return path
