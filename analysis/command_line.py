"""The entry point of an analysis script that has a --self-test: the self-test when asked for, else the
run, with bad input (an InputError, which names the file, column or frame) as one line on standard
error and exit code 2, so that a script called from scripts/validation-outputs.sh stops it cleanly."""
import sys

from eruption_table import InputError


def script_main(name, parse, run, self_test, argv):
    options = parse(argv)
    if options.self_test:
        return self_test()
    try:
        run(options)
    except InputError as error:
        print(f"{name}: error: {error}", file=sys.stderr)
        return 2
    return 0
