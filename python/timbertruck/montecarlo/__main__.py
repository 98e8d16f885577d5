"""`python -m timbertruck.montecarlo`: the command (workers find `run_chunk` as
`timbertruck.montecarlo.worker.run_chunk`, not as `__main__`'s)."""

import sys

from timbertruck.montecarlo import main

sys.exit(main())
