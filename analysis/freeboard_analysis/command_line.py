"""The entry point that every analysis command shares: argparse for the arguments (--help exits 0, a
usage error exits 2), then the command's run, with bad input (an InputError, which names the file,
group, dataset, column or frame) printed as one line on standard error and exit code 2, so that a
command called from a shell script stops it cleanly and a user sees what to fix, not a traceback."""
import argparse
import sys

from freeboard_analysis.errors import InputError

PROGRAM = "freeboard-analysis"


def new_parser(command, description):
    """An argparse parser for `command`, whose --help shows `description` as written."""
    return argparse.ArgumentParser(prog=f"{PROGRAM} {command}", description=description,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)


def report(name, error):
    """Prints an InputError as the one line a user sees; the exit code, 2."""
    print(f"{name}: error: {error}", file=sys.stderr)
    return 2


def run_command(name, parse, run, argv):
    """parse(argv), then run(options); 0, or 2 for bad input."""
    options = parse(argv)
    try:
        run(options)
    except InputError as error:
        return report(f"{PROGRAM} {name}", error)
    return 0


def script_main(name, parse, run, self_test, argv):
    """run_command for a study script that also has --self-test (options.self_test)."""
    options = parse(argv)
    if options.self_test:
        return self_test()
    try:
        run(options)
    except InputError as error:
        return report(name, error)
    return 0
