"""Run every benchmark in this folder, one after another: ``make bench``.

Each benchmark prints its own table (ours side by side with the alternative,
as ratios).  Pass ``--quick`` for a short smoke run.
"""

import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ORDER = ["ik.py", "plan.py", "simulate.py"]


def main() -> int:
    extra = sys.argv[1:]
    scripts = [HERE / name for name in ORDER if (HERE / name).exists()]
    scripts += sorted(p for p in HERE.glob("*.py") if p.name not in ORDER and p.name != Path(__file__).name)
    status = 0
    for script in scripts:
        print(f"\n=== {script.name} ===", flush=True)
        status |= subprocess.call([sys.executable, str(script), *extra])
    return status


if __name__ == "__main__":
    sys.exit(main())
