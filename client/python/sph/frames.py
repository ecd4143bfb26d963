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


def open_frames(path: str | os.PathLike) -> Iterator[Frame]:
    """Yields every frame of a frames.h5 in time order. Raises FileNotFoundError, or ValueError
    for a file that is not a result file of this project."""
    import h5py  # imported here: the rest of the client works without it

    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    with h5py.File(path, "r") as f:
        steps = sorted((n for n in f.keys() if n.startswith("Step#")), key=_step_number)
        if not steps:
            raise ValueError(f"{path}: no /Step#k groups; not a frames.h5 of sph")
        for name in steps:
            g = f[name]
            yield Frame(index=_step_number(name), time=float(g.attrs["Time"]), position=g["Position"][()],
                        velocity=g["Velocity"][()], density=g["Density"][()], pressure=g["Pressure"][()],
                        kind=g["Type"][()], phase=g["Phase"][()] if "Phase" in g else None,
                        id=g["Id"][()] if "Id" in g else None)
