"""tools/lammps_dump.py and tools/plot_trajectories.py read what LAMMPS writes (run by ctest)."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import lammps_dump  # noqa: E402
import plot_trajectories  # noqa: E402

DUMP = """ITEM: TIMESTEP
0
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS ff ff pp
0 0.57
0 1
-0.5 0.5
ITEM: ATOMS id type x y c_sdph[1]
2 1 0.3 0.2 1683
1 1 0.1 0.4 1500
ITEM: TIMESTEP
100
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS ff ff pp
0 0.57
0 1
-0.5 0.5
ITEM: ATOMS id type x y c_sdph[1]
1 1 0.11 0.41 1510
2 1 0.31 0.19 1690
"""


class DumpReading(unittest.TestCase):
    def setUp(self):
        handle, self.path = tempfile.mkstemp(suffix=".dump")
        with os.fdopen(handle, "w") as out:
            out.write(DUMP)

    def tearDown(self):
        os.remove(self.path)

    def test_frames_and_columns(self):
        frames = list(lammps_dump.frames(self.path))
        self.assertEqual([f.timestep for f in frames], [0, 100])
        first = frames[0].sorted_by("id")
        self.assertEqual(list(first["id"]), [1.0, 2.0])
        self.assertEqual(list(first["c_sdph[1]"]), [1500.0, 1683.0])
        self.assertEqual(frames[1].box[0], (0.0, 0.57))

    def test_trajectories_follow_ids(self):
        tracks = plot_trajectories.trajectories(self.path, [1, 2])
        self.assertEqual(list(tracks[1]["step"]), [0, 100])
        self.assertEqual(list(tracks[1]["x"]), [0.1, 0.11])
        self.assertEqual(list(tracks[2]["y"]), [0.2, 0.19])

    def test_malformed_file_is_rejected(self):
        with open(self.path, "w") as out:
            out.write("garbage\n")
        with self.assertRaises(ValueError):
            list(lammps_dump.frames(self.path))


if __name__ == "__main__":
    unittest.main()
