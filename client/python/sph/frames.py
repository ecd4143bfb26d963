"""Frames of a result file (frames.h5) as NumPy arrays: one Frame per /Step#k group, in time order."""
from __future__ import annotations

import dataclasses
import os
from typing import Iterator, Optional

import numpy as np


@dataclasses.dataclass
class Frame:
    """One output frame. Rows are particles, in the initial scene's order (docs/paraview.md)."""
    index: int                      # k of /Step#k (zero-padded in the file)
    time: float                     # s
    position: np.ndarray            # N x 3, m (z = 0 in 2D)
    velocity: np.ndarray            # N x 3, m/s
    density: np.ndarray             # N, kg/m^3
    pressure: np.ndarray            # N, Pa
    kind: np.ndarray                # N: 0 boundary, 1 fluid, 2 inlet buffer, 3 outlet buffer
    phase: Optional[np.ndarray]     # N, two-phase cases only
    id: Optional[np.ndarray]        # N, open boundaries only: each row's slot in the initial scene

    @property
    def fluid(self) -> np.ndarray:
        """A mask of the fluid rows."""
        return self.kind == 1


def _step_number(name: str) -> int:
    return int(name.split("#", 1)[1])


def _frame(index: int, g) -> Frame:
    return Frame(index=index, time=float(g.attrs["Time"]), position=g["Position"][()],
                 velocity=g["Velocity"][()], density=g["Density"][()], pressure=g["Pressure"][()],
                 kind=g["Type"][()], phase=g["Phase"][()] if "Phase" in g else None,
                 id=g["Id"][()] if "Id" in g else None)


def _steps(f, path: str) -> list[str]:
    steps = sorted((n for n in f.keys() if n.startswith("Step#")), key=_step_number)
    if not steps:
        raise ValueError(f"{path}: no /Step#k groups; not a frames.h5 of sph")
    return steps


def _checked_path(path: str | os.PathLike) -> str:
    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    return path


def open_frames(path: str | os.PathLike) -> Iterator[Frame]:
    """Yields every frame of a frames.h5 in time order. Raises FileNotFoundError, or ValueError
    for a file that is not a result file of this project."""
    import h5py  # imported here: the rest of the client works without it

    path = _checked_path(path)
    with h5py.File(path, "r") as f:
        for name in _steps(f, path):
            yield _frame(_step_number(name), f[name])


def last_frame(path: str | os.PathLike) -> Frame:
    """The last frame of a frames.h5, read without the others. Errors as open_frames."""
    import h5py

    path = _checked_path(path)
    with h5py.File(path, "r") as f:
        name = _steps(f, path)[-1]
        return _frame(_step_number(name), f[name])


def case_of(path: str | os.PathLike) -> dict:
    """The case a frames.h5 was computed from (its root attribute "case", the resolved case as
    JSON); {} where the file has none."""
    import json

    import h5py

    path = _checked_path(path)
    with h5py.File(path, "r") as f:
        text = f.attrs.get("case")
        if text is None:
            return {}
        return json.loads(text.decode() if isinstance(text, bytes) else text)
