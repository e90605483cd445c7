"""Bad input of an analysis command: a missing file, group, dataset, column, eruption or frame, or a file
of the wrong kind. The message names the file and what is wrong with it; the command's entry point
(command_line.py) prints it as one line on standard error and exits with 2."""


class InputError(Exception):
    """Bad input; the message names the file and the missing or wrong part."""
