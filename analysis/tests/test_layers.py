"""The planes that the field plots show of a 3D run (freeboard_analysis/layers.py), on a synthetic
snapshot and averages file of nz = 3 cell layers whose fields differ per layer in known ways
(synthetic.layered_fields): by default the depth average, with --layer K layer K, both to their closed
forms in the CSV tables (9 significant digits, hence the 1e-8 relative tolerance); a layer out of range
exits with 2."""
import os
import tempfile
import unittest

import numpy as np

from freeboard_analysis.layers import plane
from freeboard_analysis.plot_particles import in_layer
from synthetic import layered_fields, run_command, write_averages, write_snapshot

NX, NY, NZ = 4, 5, 3
TOLERANCE = 1e-8   # relative: the CSV's %.9g


def read_table(path):
    return np.genfromtxt(path, delimiter=",", names=True)


class LayersTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.addCleanup(self.folder.cleanup)
        self.void_fraction, self.velocity, self.tracer = layered_fields(NX, NY, NZ)
        self.snapshot = self.path("snapshot.h5")
        write_snapshot(self.snapshot, self.void_fraction, self.velocity, self.tracer)
        self.averages = self.path("averages.h5")
        write_averages(self.averages, self.void_fraction, self.velocity)
        self.i = np.tile(np.arange(NX), NY)   # the CSV's cells in row order, i fastest

    def path(self, name):
        return os.path.join(self.folder.name, name)

    def assert_column(self, values, expected):
        np.testing.assert_allclose(values, expected, rtol=TOLERANCE, atol=0)

    def test_plane(self):
        """The default plane is the mean over z; a chosen layer is that layer; one layer stays as it is."""
        self.assert_column(plane(self.void_fraction)[0], 0.6 + 0.01 * np.arange(NX))
        self.assert_column(plane(self.void_fraction, 2)[0], 0.7 + 0.01 * np.arange(NX))
        single = self.void_fraction[:1]
        self.assertEqual(plane(single).tobytes(), single[0].tobytes())

    def test_plif_depth_average_and_layer(self):
        for arguments, k in (((), None), (("--layer", "0"), 0), (("--layer", "2"), 2)):
            picture = self.path(f"plif-{k}.png")
            code, _, error = run_command("plot-plif", self.snapshot, picture, *arguments)
            self.assertEqual(code, 0, error)
            table = read_table(self.path(f"plif-{k}.csv"))
            weight = 2.0 if k is None else k + 1.0            # the mean of k + 1 over k = 0, 1, 2 is 2
            self.assert_column(table["mass_fraction"], 0.2 * weight)
            self.assert_column(table["void_fraction"], 0.4 + 0.1 * weight + 0.01 * self.i)
            self.assert_column(table["u_x_m_per_s"], weight)
            self.assert_column(table["u_y_m_per_s"], weight * self.i)

    def test_average_gas_and_profiles(self):
        for arguments, k in (((), None), (("--layer", "1"), 1)):
            weight = 2.0 if k is None else k + 1.0
            prefix = self.path(f"fig5a-{k}")
            code, _, error = run_command("plot-average-gas", self.averages, prefix, *arguments)
            self.assertEqual(code, 0, error)
            table = read_table(prefix + ".csv")
            self.assert_column(table["u_x_m_per_s"], weight)
            self.assert_column(table["u_y_m_per_s"], weight * self.i)
            self.assert_column(table["void_fraction"], 0.4 + 0.1 * weight + 0.01 * self.i)
            prefix = self.path(f"fig5b-{k}")
            code, _, error = run_command("plot-velocity-profiles", 0.05, prefix, f"a={self.averages}", *arguments)
            self.assertEqual(code, 0, error)
            self.assert_column(read_table(prefix + ".csv")["u_y_a_m_per_s"], weight * np.arange(NX))

    def test_pictures_with_layers(self):
        """The picture-only commands draw the default and a chosen layer, and refuse a layer out of range."""
        cores = self.path("vortex_cores.csv")
        with open(cores, "w") as file:
            file.write("time_s,track,centre_x_m,centre_y_m,equivalent_radius_m,sense\n")
        commands = (("plot-voidage", self.snapshot), ("plot-vortices", self.snapshot, cores),
                    ("plot-particles", self.snapshot))
        for command in commands:
            for arguments in ((), ("--layer", "1")):
                code, _, error = run_command(*command, self.path(command[0] + ".png"), *arguments)
                self.assertEqual(code, 0, f"{command[0]} {arguments}: {error}")
            code, _, error = run_command(*command, self.path(command[0] + ".png"), "--layer", "3")
            self.assertEqual(code, 2, f"{command[0]} --layer 3")
            self.assertIn("--layer 3", error)
            self.assertEqual(len(error.strip().splitlines()), 1, error)

    def test_particles_in_layer(self):
        """Particles at the centres of the three layers of 3 mm: --layer K keeps the one of layer K."""
        z = np.array([0.0015, 0.0045, 0.0075])
        case = {"domain": {"size": [0.04, 0.1, 0.009]}, "flow": {"cells": [NX, NY, NZ]}}
        for layer in range(NZ):
            self.assertEqual(list(np.flatnonzero(in_layer(z, layer, case, "case"))), [layer])


if __name__ == "__main__":
    unittest.main()
