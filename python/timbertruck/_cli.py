"""The options every study takes from whoever starts it: the FMUs and the `timbertruck`
command. A launcher that passes some of them itself (`timbertruck bridge` passes --master,
`cargo xtask bridge` also the FMUs) names them in TIMBERTRUCK_PASSED and its own command in
TIMBERTRUCK_PROG, so that --help shows the user's options only and the usage names the
command the user typed."""

import argparse
import os
import shutil

from timbertruck import bundle

PASSED = [s for s in os.environ.get("TIMBERTRUCK_PASSED", "").split(",") if s]


def parser(prog: str, doc: str) -> argparse.ArgumentParser:
    return argparse.ArgumentParser(
        prog=os.environ.get("TIMBERTRUCK_PROG", prog),
        description=doc.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def add_inputs(a: argparse.ArgumentParser, fmu_help: str, bridge_help: str, master_help: str):
    """--fmu, --bridge-fmu and --master; checked by `check_inputs` after parsing. Each defaults
    to what the wheel bundles (`timbertruck.bundle`); the master, without a bundle, to the
    `timbertruck` on PATH."""

    def hide(flag, text):
        return argparse.SUPPRESS if flag in PASSED else text

    bundled = " (default: the bundled one)"
    a.add_argument("--fmu", default=bundle.default(bundle.fmu_path, "TimberTruck"), help=hide("--fmu", fmu_help + bundled))
    a.add_argument("--bridge-fmu", default=bundle.default(bundle.fmu_path, "Bridge"), help=hide("--bridge-fmu", bridge_help + bundled))
    master = bundle.default(bundle.command_path) or shutil.which("timbertruck")
    a.add_argument("--master", default=master, help=hide("--master", master_help))


def check_inputs(a: argparse.ArgumentParser, o, need_bridge: bool, need_master: bool):
    for flag, need in (("--fmu", True), ("--bridge-fmu", need_bridge), ("--master", need_master)):
        p = getattr(o, flag[2:].replace("-", "_"))
        if p is None and need:
            a.error(
                f"{flag} is required: this install of timbertruck bundles no FMUs or command "
                f"(a platform wheel does; from the repository, `cargo xtask {a.prog.split()[-1]}` passes them)"
            )
        if p is not None and not os.path.isfile(p):
            a.error(f"{flag} {p}: no such file")
