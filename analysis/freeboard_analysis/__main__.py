"""The one entry point of the analysis commands: `freeboard-analysis COMMAND [ARGUMENTS]`, each command a
module of this package with COMMAND, SUMMARY and main(argv) (command_line.py), and `self-test [COMMAND
...]`, which runs the self-tests of the commands that have one (all of them without a name). Modules are
imported only when their command runs, so that --help answers at once."""
import importlib
import sys

from freeboard_analysis.command_line import PROGRAM

# Command name -> module; the order of `freeboard-analysis --help`.
COMMANDS = {
    "plot-particles": "plot_particles",
    "plot-voidage": "plot_voidage",
    "plot-plif": "plot_plif",
    "animate-plif": "animate_plif",
    "plot-eruption-plif": "plot_eruption_plif",
    "plot-vortices": "plot_vortices",
    "plot-average-gas": "plot_average_gas",
    "plot-velocity-profiles": "plot_velocity_profiles",
    "bubble-statistics": "bubble_statistics",
    "fluidisation-curve": "fluidisation_curve",
    "pressure-spectrum": "pressure_spectrum",
}
# The commands with a self-test (a function self_test() returning an exit code).
SELF_TESTS = ("plot-eruption-plif", "bubble-statistics", "pressure-spectrum")


def module_of(command):
    return importlib.import_module(f"freeboard_analysis.{COMMANDS[command]}")


def usage():
    lines = [f"usage: {PROGRAM} COMMAND [ARGUMENTS]   ({PROGRAM} COMMAND --help for one command)", "",
             "Figures and tables from Freeboard's run folders.", "", "commands:"]
    for command in COMMANDS:
        lines.append(f"  {command:24s}{module_of(command).SUMMARY}")
    lines.append(f"  {'self-test [COMMAND ...]':24s}the self-tests of {', '.join(SELF_TESTS)} (all without a name)")
    return "\n".join(lines)


def self_test(names):
    """Runs the named self-tests (all without a name); 0 when every one passes, 2 for an unknown name."""
    unknown = [name for name in names if name not in SELF_TESTS]
    if unknown:
        print(f"{PROGRAM} self-test: error: no self-test {', '.join(unknown)} (there are: {', '.join(SELF_TESTS)})",
              file=sys.stderr)
        return 2
    worst = 0
    for name in names or SELF_TESTS:
        print(f"self_test_command={name}")
        worst = max(worst, module_of(name).self_test() or 0)
    return worst


def main(argv):
    if not argv:
        print(usage(), file=sys.stderr)
        return 2
    if argv[0] in ("-h", "--help"):
        print(usage())
        return 0
    command, arguments = argv[0], argv[1:]
    if command == "self-test":
        if any(argument in ("-h", "--help") for argument in arguments):
            print(f"usage: {PROGRAM} self-test [COMMAND ...]\n\nRuns the self-tests of {', '.join(SELF_TESTS)} "
                  "on synthetic inputs (all without a name); exit code 0 when all pass.")
            return 0
        return self_test(arguments)
    if command not in COMMANDS:
        print(f"{PROGRAM}: error: no command '{command}' (run {PROGRAM} --help for the list)", file=sys.stderr)
        return 2
    return module_of(command).main(arguments)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
