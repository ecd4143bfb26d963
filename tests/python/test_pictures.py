"""sph.pictures (client/python/sph/pictures.py): a drawn frame, two layers of fluid between two
walls, rendered; each particle's square must carry its colour (phase, wall, paler buffer) at the
pixel its position maps to, the strips must split x evenly, and bad windows must be refused."""
import os
import tempfile
import unittest

import h5py
import numpy as np

from sph import pictures
from sph.frames import Frame, case_of, last_frame

DP = 0.001


def layered_frame() -> Frame:
    """Walls at the bottom and top rows, phase 0 below y = 5 dp, phase 1 above; 40 x 12 lattice;
    the rightmost column an outlet buffer."""
    xs, ys = np.meshgrid(np.arange(40), np.arange(12), indexing="ij")
    x = (xs.ravel() + 0.5) * DP
    y = (ys.ravel() + 0.5) * DP
    kind = np.ones(x.size, dtype=np.int32)
    kind[(ys.ravel() == 0) | (ys.ravel() == 11)] = 0
    kind[(xs.ravel() == 39) & (kind == 1)] = 3
    phase = (ys.ravel() >= 6).astype(np.int32)
    pos = np.stack([x, y, np.zeros_like(x)], axis=1)
    zeros = np.zeros(x.size)
    return Frame(index=7, time=0.5, position=pos, velocity=np.zeros_like(pos), density=zeros, pressure=zeros,
                 kind=kind, phase=phase, id=None)


class Pictures(unittest.TestCase):
    def pixel(self, image, i, j, strip_height, strip=0, p=2):
        """The colour of lattice cell (i, j) of a strip (j from the bottom)."""
        top = strip * (strip_height + pictures.STRIP_GAP) + pictures.STRIP_GAP
        return image.getpixel((i * p, top + strip_height - p - j * p))

    def test_each_particle_in_its_colour(self):
        f = layered_frame()
        img = pictures.render(f, DP, (0, 40 * DP), (0, 12 * DP), strips=1, pixels_per_dp=2)
        self.assertEqual(img.size, (80, 24 + pictures.STRIP_GAP))
        self.assertEqual(self.pixel(img, 3, 0, 24), pictures.WALL)
        self.assertEqual(self.pixel(img, 3, 11, 24), pictures.WALL)
        self.assertEqual(self.pixel(img, 3, 2, 24), pictures.PHASE_COLOURS[0])
        self.assertEqual(self.pixel(img, 20, 9, 24), pictures.PHASE_COLOURS[1])
        self.assertEqual(self.pixel(img, 39, 9, 24), pictures._paler(pictures.PHASE_COLOURS[1]))
        self.assertNotEqual(pictures._paler(pictures.PHASE_COLOURS[1]), pictures.PHASE_COLOURS[1])

    def test_strips_split_x(self):
        f = layered_frame()
        img = pictures.render(f, DP, (0, 40 * DP), (0, 12 * DP), strips=4, pixels_per_dp=2)
        self.assertEqual(img.size, (20, 4 * (24 + pictures.STRIP_GAP)))
        # x = 25.5 dp lies in the third strip (20 to 30 dp), in its sixth column.
        self.assertEqual(self.pixel(img, 5, 9, 24, strip=2), pictures.PHASE_COLOURS[1])
        self.assertEqual(self.pixel(img, 9, 9, 24, strip=3), pictures._paler(pictures.PHASE_COLOURS[1]))

    def test_window_outside_is_background(self):
        f = layered_frame()
        img = pictures.render(f, DP, (-10 * DP, 40 * DP), (0, 12 * DP), strips=1, pixels_per_dp=1)
        self.assertEqual(img.getpixel((2, pictures.STRIP_GAP + 5)), pictures.BACKGROUND)

    def test_bad_windows_refused(self):
        f = layered_frame()
        with self.assertRaisesRegex(ValueError, "max > min"):
            pictures.render(f, DP, (1, 0), (0, 1))
        with self.assertRaisesRegex(ValueError, "positive"):
            pictures.render(f, 0, (0, 1), (0, 1))
        with self.assertRaisesRegex(ValueError, "too large"):
            pictures.render(f, 1e-7, (0, 1), (0, 1))

    def test_main_reads_the_last_frame_and_the_case_window(self):
        d = tempfile.mkdtemp(prefix="sph_pictures_")
        path = os.path.join(d, "frames.h5")
        f = layered_frame()
        with h5py.File(path, "w") as h:
            h.attrs["case"] = ('{"particle_spacing": 0.001, "phases": [{"name": "water"}, {"name": "oil"}],'
                               ' "flow_regime": {"duct_top": 0.011}}')
            for k, t in ((0, 0.0), (7, 0.5)):
                g = h.create_group(f"Step#{k:06d}")
                g.attrs["Time"] = t
                for name, v in (("Position", f.position), ("Velocity", f.velocity), ("Density", f.density),
                                ("Pressure", f.pressure), ("Type", f.kind), ("Phase", f.phase)):
                    g[name] = v
        self.assertEqual(last_frame(path).time, 0.5)
        self.assertEqual(pictures.phase_names(case_of(path)), ["water", "oil"])
        out = os.path.join(d, "p.png")
        self.assertEqual(pictures.main([path, "-o", out]), 0)
        self.assertTrue(os.path.getsize(out) > 0)
        self.assertEqual(pictures.main([os.path.join(d, "none.h5"), "-o", out]), 1)


if __name__ == "__main__":
    unittest.main()
