"""python -m hovalid FILE...: the command-line tool shipped in this package, with all
its options (hovalid --help); its exit status is the tool's."""
import os
import sys

from . import cli_path


def main() -> None:
    exe = cli_path()
    if not os.access(exe, os.X_OK):
        sys.exit(f"hovalid: the command-line tool is missing from the package ({exe})")
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(exe, [exe] + sys.argv[1:])  # the tool replaces this process: signals, stdin, exit status


if __name__ == "__main__":
    main()
