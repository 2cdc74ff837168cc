#!/usr/bin/python3
"""Read LAMMPS text dumps (dump custom / dump atom) into numpy arrays, one frame a time."""

import numpy as np


class Frame:
    """One snapshot: timestep, box bounds ((lo, hi) per axis) and a column per dumped field."""

    def __init__(self, timestep, box, columns, data):
        self.timestep = timestep
        self.box = box
        self.columns = columns
        self._data = data

    def __getitem__(self, name):
        return self._data[:, self.columns.index(name)]

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return self._data.shape[0]

    def sorted_by(self, name="id"):
        order = np.argsort(self[name], kind="stable")
        return Frame(self.timestep, self.box, self.columns, self._data[order])


def frames(path):
    """Yield the frames of a dump file in order."""
    with open(path) as handle:
        line = handle.readline()
        while line:
            if not line.startswith("ITEM: TIMESTEP"):
                raise ValueError(f"{path}: expected 'ITEM: TIMESTEP', found {line!r}")
            timestep = int(handle.readline())
            if not handle.readline().startswith("ITEM: NUMBER OF ATOMS"):
                raise ValueError(f"{path}: malformed header at timestep {timestep}")
            count = int(handle.readline())
            box_header = handle.readline()
            if not box_header.startswith("ITEM: BOX BOUNDS"):
                raise ValueError(f"{path}: no box bounds at timestep {timestep}")
            box = [tuple(float(v) for v in handle.readline().split()[:2]) for _ in range(3)]
            atoms_header = handle.readline()
            if not atoms_header.startswith("ITEM: ATOMS"):
                raise ValueError(f"{path}: no ATOMS section at timestep {timestep}")
            columns = atoms_header.split()[2:]
            rows = [handle.readline().split() for _ in range(count)]
            data = np.array(rows, dtype=float).reshape(count, len(columns))
            yield Frame(timestep, box, columns, data)
            line = handle.readline()
