//! `cargo xtask montecarlo`: the truck over ISO 8608 road realisations × speeds × loads ×
//! spans on Dask (an embedded local cluster, an existing cluster by address, or serial). It
//! builds the FMUs, prepares the pinned venv (which holds dask and distributed, so that
//! `target/venv/bin/dask scheduler` / `dask worker` start a cluster of the same versions) and
//! runs `xtask/montecarlo.py` with this binary as the native master of the coupled cases.

use crate::bridge::run_product_script;
use crate::util::Result;

pub fn cmd(args: &[String]) -> Result {
    run_product_script("montecarlo.py", "--master", args)
}
