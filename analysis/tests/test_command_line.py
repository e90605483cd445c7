"""The command-line contract of every analysis command: --help exits with 0; a missing input file, a
file of the wrong kind (a CSV for a snapshot, a snapshot without /gas for a gas plot, an HDF5 file for
a CSV table) and a missing output folder exit with 2 and one line on standard error naming the file;
the launcher analysis/freeboard-analysis runs from any folder."""
import os
import subprocess
import tempfile
import unittest

from freeboard_analysis.__main__ import COMMANDS
from synthetic import layered_fields, run_command, write_averages, write_snapshot

LAUNCHER = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "freeboard-analysis")


class CommandLineTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        folder = cls.folder.name
        fields = layered_fields(4, 5, 1)
        cls.snapshot = os.path.join(folder, "particles_000001.h5")
        write_snapshot(cls.snapshot, *fields)
        cls.particles_only = os.path.join(folder, "dem_only.h5")
        write_snapshot(cls.particles_only, *fields, with_gas=False)
        cls.averages = os.path.join(folder, "averages.h5")
        write_averages(cls.averages, fields[0], fields[1])
        cls.csv = os.path.join(folder, "table.csv")
        with open(cls.csv, "w") as file:
            file.write("time_s,value\n0.1,2\n")
        cls.missing = os.path.join(folder, "no-such-file.h5")
        cls.out = os.path.join(folder, "out")

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def assert_bad_input(self, argv, *needles):
        code, _, error = run_command(*argv)
        self.assertEqual(code, 2, f"{argv}: exit {code}, stderr {error!r}")
        self.assertEqual(len(error.strip().splitlines()), 1, f"{argv}: {error!r}")
        self.assertNotIn("Traceback", error)
        for needle in needles:
            self.assertIn(needle, error, f"{argv}")

    def test_help(self):
        for command in list(COMMANDS) + ["self-test"]:
            code, out, _ = run_command(command, "--help")
            self.assertEqual(code, 0, command)
            self.assertIn("usage:", out, command)
        code, out, _ = run_command("--help")
        self.assertEqual(code, 0)
        for command in COMMANDS:
            self.assertIn(command, out)

    def test_launcher(self):
        """The launcher from another folder: --help, and an unknown command exits with 2."""
        help_run = subprocess.run([LAUNCHER, "plot-voidage", "--help"], cwd="/", capture_output=True, text=True)
        self.assertEqual(help_run.returncode, 0, help_run.stderr)
        unknown = subprocess.run([LAUNCHER, "plot-nothing"], cwd="/", capture_output=True, text=True)
        self.assertEqual(unknown.returncode, 2)
        self.assertIn("plot-nothing", unknown.stderr)

    def test_usage_errors(self):
        """A missing positional argument, or one that is not a number, is argparse's exit 2."""
        self.assertEqual(run_command("plot-voidage")[0], 2)
        self.assertEqual(run_command("plot-voidage", self.snapshot, self.out + ".png", "two")[0], 2)
        self.assertEqual(run_command("plot-velocity-profiles", "0.28", self.out, "no-label")[0], 2)

    def test_missing_files(self):
        missing, out = self.missing, self.out
        covered = set()
        for argv in (("plot-particles", missing, out + ".png"),
                     ("plot-voidage", missing, out + ".png"),
                     ("plot-plif", missing, out + ".png"),
                     ("plot-vortices", missing, self.csv, out + ".png"),
                     ("plot-vortices", self.snapshot, missing, out + ".png"),
                     ("animate-plif", missing, out),
                     ("plot-eruption-plif", os.path.dirname(self.snapshot), missing, out),
                     ("plot-average-gas", missing, out),
                     ("plot-velocity-profiles", "0.28", out, f"a={missing}"),
                     ("bubble-statistics", missing, out),
                     ("fluidisation-curve", missing, out),
                     ("pressure-spectrum", missing, out)):
            with self.subTest(argv=argv):
                self.assert_bad_input(argv, missing)
                covered.add(argv[0])
        self.assertEqual(covered, set(COMMANDS), "a command without a missing-file check")

    def test_wrong_kind(self):
        out, snapshot, csv, averages, dem_only = self.out, self.snapshot, self.csv, self.averages, self.particles_only
        run_dir = os.path.dirname(snapshot)
        for argv, named, needle in ((("plot-particles", csv, out + ".png"), csv, "not an HDF5 file"),
                                    (("plot-voidage", csv, out + ".png"), csv, "not an HDF5 file"),
                                    (("plot-voidage", dem_only, out + ".png"), dem_only, "/gas"),
                                    (("plot-plif", dem_only, out + ".png"), dem_only, "/gas"),
                                    (("plot-vortices", averages, csv, out + ".png"), averages, "/gas"),
                                    (("plot-vortices", snapshot, snapshot, out + ".png"), snapshot, "not a CSV"),
                                    (("plot-vortices", snapshot, csv, out + ".png"), csv, "missing column"),
                                    (("plot-particles", averages, out + ".png"), averages, "/particles"),
                                    (("plot-average-gas", snapshot, out), snapshot, "/averages"),
                                    (("plot-velocity-profiles", "0.28", out, f"a={snapshot}"), snapshot, "/averages"),
                                    (("plot-eruption-plif", run_dir, csv, out), csv, "missing column"),
                                    (("bubble-statistics", run_dir, out), "bed_surface.csv", "no such file"),
                                    (("pressure-spectrum", snapshot, out), snapshot, "not a CSV")):
            with self.subTest(argv=argv):
                self.assert_bad_input(argv, named, needle)

    def test_missing_output_folder(self):
        picture = os.path.join(self.folder.name, "no-such-folder", "voidage.png")
        self.assert_bad_input(("plot-voidage", self.snapshot, picture), "no-such-folder")

    def test_missing_tracer(self):
        self.assert_bad_input(("plot-plif", self.snapshot, self.out + ".png", "acetone"), "acetone", "orifice_gas")

    def test_unknown_self_test(self):
        self.assertEqual(run_command("self-test", "plot-nothing")[0], 2)


if __name__ == "__main__":
    unittest.main()
