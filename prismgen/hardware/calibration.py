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
from typing import Annotated

import yaml
from pydantic import BaseModel, Field, field_validator

from prismgen.hardware.errors import HardwareConfigError, RigConfigError
from prismgen.model import schema
from prismgen.safeio import atomic_write_text


class _ChannelFile(BaseModel):
    model_config = schema.STRICT
    offset_counts: float
    gain_n_per_count: float
    rms_residual_n: float | None = Field(None, ge=0)
    points: list[Annotated[list[float], Field(min_length=2, max_length=2)]] = Field(
        default_factory=list
    )  # [load N, counts]
    note: str = ""

    @field_validator("gain_n_per_count")
    @classmethod
    def _nonzero(cls, v: float) -> float:
        if v == 0:
            raise ValueError("must not be 0")
        return v


class _CalibrationFile(BaseModel):
    """The calibration YAML (hardware/tension_calibration.yaml)."""

    model_config = schema.STRICT
    comment: str = ""
    board_id: int | None = Field(None, ge=0, le=255)
    formula: str = ""
    channels: dict[str, _ChannelFile] = Field(min_length=1)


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
        """Read and check a calibration file (RigConfigError, file:line:col, exit 2)."""
        doc = schema.load_yaml(path, "calibration file", error=RigConfigError)
        f = schema.validate(_CalibrationFile, doc, RigConfigError)
        chans = {
            w: ChannelCalibration(
                c.offset_counts,
                c.gain_n_per_count,
                [(p[0], p[1]) for p in c.points],
                c.rms_residual_n,
                c.note,
            )
            for w, c in f.channels.items()
        }
        return cls(chans, f.board_id, Path(path), f.comment)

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
        atomic_write_text(path, yaml.safe_dump(doc, sort_keys=False), "calibration file")
        self.path = path
        return path
