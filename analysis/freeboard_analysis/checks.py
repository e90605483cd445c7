"""What the self-tests of the analysis commands and of the studies share: the list of failed checks, each a
computed value against the value it must have, the report that ctest reads (FAIL lines, then
self_test=passed or failed and checks_failed=N; exit 1 on any failure), and running a command's entry
point quietly or with its error output caught, so that a test can check what a user would see."""
import contextlib
import io
import os


class Checks:
    def __init__(self):
        self.failures = []

    def near(self, name, value, expected, tolerance=1e-8):
        """value within tolerance x max(1, |expected|) of expected; tolerance 0 asks for equality."""
        if not abs(value - expected) <= tolerance * max(1.0, abs(expected)):
            self.failures.append(f"{name} = {value!r}, expected {expected!r}")

    def fail(self, message):
        self.failures.append(message)

    def report(self):
        """Prints the failures and the verdict; the exit code of the self-test."""
        for failure in self.failures:
            print(f"FAIL {failure}")
        print(f"self_test={'passed' if not self.failures else 'failed'}\nchecks_failed={len(self.failures)}")
        return 0 if not self.failures else 1


def quietly(function, *arguments):
    """function(*arguments) with its standard output discarded; returns its result."""
    with open(os.devnull, "w") as quiet, contextlib.redirect_stdout(quiet):
        return function(*arguments)


def exit_and_error(main, arguments):
    """(exit code, standard error text) of main(arguments)."""
    error = io.StringIO()
    with contextlib.redirect_stderr(error):
        code = main(arguments)
    return code, error.getvalue()
