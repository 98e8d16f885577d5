"""The `timbertruck` console script of the wheel: runs the bundled command (Rust), with this
Python as the one its Python studies and plots run in (TIMBERTRUCK_PYTHON), so that
`timbertruck bridge`, `timbertruck montecarlo` and the study's plots use the environment that
has the package, whatever `python3` is on PATH."""

import os
import subprocess
import sys

from timbertruck import bundle


def main():
    try:
        exe = bundle.command_path()
    except bundle.NotBundled as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    env = dict(os.environ)
    env.setdefault("TIMBERTRUCK_PYTHON", sys.executable)
    args = [os.fspath(exe), *sys.argv[1:]]
    if os.name == "posix":
        # Replaces this process: signals and the exit status are the command's own.
        os.execve(args[0], args, env)
    return subprocess.run(args, env=env).returncode


if __name__ == "__main__":
    sys.exit(main())
