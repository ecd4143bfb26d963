"""A picture of a frame coloured by phase: each particle one square of dp on a raster, walls grey,
open-boundary buffers paler than the fluid. A long duct is cut along x into strips stacked top to
bottom, so a 3 m duct of 20 mm reads at particle resolution on one page.

    python3 -m sph.pictures runs/job/frames.h5 -o duct.png            # the last frame, the case's duct
    python3 -m sph.pictures frames.h5 -o junction.png --x -0.15 0.25 --y -0.1 0.1 --strips 1

Without --x/--y the window is the case's flow_regime window (x_min..x_max, duct_bottom..duct_top),
widened by the walls' thickness, or else every particle. Needs NumPy, h5py and Pillow.
"""
from __future__ import annotations

import argparse
import sys
from typing import Optional, Sequence

import numpy as np

from .frames import Frame, case_of, last_frame

# One colour per phase index (phase 0 first), then walls, the background and the strips' labels.
PHASE_COLOURS = [(31, 119, 180), (230, 159, 0), (0, 158, 115), (204, 121, 167)]
WALL = (110, 110, 110)
BACKGROUND = (255, 255, 255)
TEXT = (0, 0, 0)
STRIP_GAP = 14  # pixels between strips, room for a strip's label


def _paler(colour: tuple[int, int, int]) -> tuple[int, int, int]:
    return tuple(int(c + (255 - c) * 0.55) for c in colour)


def _colours(frame: Frame) -> np.ndarray:
    """N x 3 colours: walls grey, fluid by phase, inlet and outlet buffers paler."""
    n = frame.kind.shape[0]
    phase = frame.phase.astype(int).ravel() if frame.phase is not None else np.zeros(n, dtype=int)
    table = np.array(PHASE_COLOURS, dtype=np.uint8)
    pale = np.array([_paler(c) for c in PHASE_COLOURS], dtype=np.uint8)
    kind = frame.kind.astype(int).ravel()
    out = np.where((kind == 1)[:, None], table[phase % len(table)], pale[phase % len(pale)])
    out[kind == 0] = WALL
    return out


def render(frame: Frame, dp: float, x: Sequence[float], y: Sequence[float], strips: int = 1,
           pixels_per_dp: int = 2):
    """The frame's particles inside x × y as a Pillow image: `strips` strips of equal length along
    x, stacked top to bottom, each labelled with its x range. Raises ValueError on an empty window."""
    from PIL import Image, ImageDraw

    x0, x1 = float(x[0]), float(x[1])
    y0, y1 = float(y[0]), float(y[1])
    if not (x1 > x0 and y1 > y0):
        raise ValueError(f"window x {x0}..{x1}, y {y0}..{y1}: each range must have max > min")
    if dp <= 0 or strips < 1 or pixels_per_dp < 1:
        raise ValueError(f"dp {dp}, strips {strips}, pixels_per_dp {pixels_per_dp}: each must be positive")
    length = (x1 - x0) / strips
    width = int(np.ceil(length / dp)) * pixels_per_dp
    height = int(np.ceil((y1 - y0) / dp)) * pixels_per_dp
    if width * height * strips > 64_000_000:
        raise ValueError(f"{width} x {height} pixels x {strips} strips is too large a picture: "
                         "fewer pixels_per_dp or a smaller window")
    page = Image.new("RGB", (width, strips * (height + STRIP_GAP)), BACKGROUND)
    draw = ImageDraw.Draw(page)
    px, py = frame.position[:, 0], frame.position[:, 1]
    colours = _colours(frame)
    # Walls first, so fluid over a wall's edge stays visible.
    order = np.argsort(frame.kind.ravel() != 0, kind="stable")
    for s in range(strips):
        sx0 = x0 + s * length
        inside = (px >= sx0) & (px < sx0 + length) & (py >= y0) & (py < y1)
        rows = order[inside[order]]
        raster = np.full((height, width, 3), BACKGROUND, dtype=np.uint8)
        i = ((px[rows] - sx0) / dp).astype(int) * pixels_per_dp
        j = (height - pixels_per_dp) - ((py[rows] - y0) / dp).astype(int) * pixels_per_dp
        for di in range(pixels_per_dp):
            for dj in range(pixels_per_dp):
                raster[np.clip(j + dj, 0, height - 1), np.clip(i + di, 0, width - 1)] = colours[rows]
        top = s * (height + STRIP_GAP) + STRIP_GAP
        page.paste(Image.fromarray(raster), (0, top))
        draw.text((2, top - STRIP_GAP + 1), f"x = {sx0:.3f} to {sx0 + length:.3f} m", fill=TEXT)
    return page


def _window(case: dict, frame: Frame) -> tuple[list[float], list[float]]:
    """The case's duct (flow_regime's window, with its walls' layers above and below), where the
    case names one; else the extent of the particles."""
    p = frame.position
    x = [float(p[:, 0].min()), float(p[:, 0].max()) + 1e-12]
    y = [float(p[:, 1].min()), float(p[:, 1].max()) + 1e-12]
    if "flow_regime" not in case:
        return x, y
    regime = case["flow_regime"]  # proto3 JSON leaves out the fields at 0
    wall = 4 * float(case.get("particle_spacing", 0))
    if "x_min" in regime or "x_max" in regime:
        x = [float(regime.get("x_min", 0)), float(regime.get("x_max", 0))]
    y = [float(regime.get("duct_bottom", 0)) - wall, float(regime.get("duct_top", 0)) + wall]
    return x, y


def phase_names(case: dict) -> list[str]:
    return [str(p.get("name", f"phase {k}")) for k, p in enumerate(case.get("phases") or [])]


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m sph.pictures", description=__doc__.split("\n\n")[0])
    ap.add_argument("frames", help="a frames.h5 of a job")
    ap.add_argument("-o", "--output", required=True, help="the picture to write (.png)")
    ap.add_argument("--x", nargs=2, type=float, metavar=("MIN", "MAX"), help="m; default: the case's duct")
    ap.add_argument("--y", nargs=2, type=float, metavar=("MIN", "MAX"), help="m; default: the case's duct")
    ap.add_argument("--strips", type=int, default=0,
                    help="strips along x (default: one per 12 window heights, 6 at most)")
    ap.add_argument("--pixels-per-dp", type=int, default=2)
    a = ap.parse_args(argv)
    try:
        case = case_of(a.frames)
        frame = last_frame(a.frames)
        dp = float(case.get("particle_spacing", 0))
        if dp <= 0:
            raise ValueError(f"{a.frames}: the file names no particle_spacing")
        x, y = _window(case, frame)
        x, y = a.x or x, a.y or y
        strips = a.strips or max(1, min(6, round((x[1] - x[0]) / (y[1] - y[0]) / 12)))
        render(frame, dp, x, y, strips, a.pixels_per_dp).save(a.output)
    except (OSError, ValueError) as e:
        print(f"sph.pictures: {e}", file=sys.stderr)
        return 1
    names = phase_names(case)
    legend = ", ".join(f"{n}: rgb{PHASE_COLOURS[k % len(PHASE_COLOURS)]}" for k, n in enumerate(names))
    print(f"{a.output}: t = {frame.time:g} s, x {x[0]:g}..{x[1]:g} m, y {y[0]:g}..{y[1]:g} m, {strips} strips"
          + (f"; {legend}" if legend else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
