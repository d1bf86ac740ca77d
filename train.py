"""Train one run: ``python train.py domain=point_maze progression=friction seed=3``.
Sweeps: ``python train.py -m domain=gridworld,point_maze seed=0,1,2`` (add
``hydra/launcher=joblib`` for parallel jobs, ``hydra/launcher=slurm`` for a cluster)."""

import sys
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from runner import ConfigError, FolderBusy, NotApplicable
from runner.folder import drop_unstarted
from runner.run import check_out_dir, run


@hydra.main(version_base="1.3", config_path="conf", config_name="config")
def main(cfg: DictConfig) -> float:
    hc = HydraConfig.get()
    out = Path(hc.runtime.output_dir)
    try:
        return run(cfg, out_dir=out)
    except (NotApplicable, FolderBusy) as e:
        # a sweep skips the cell: the paper's matrix has holes, and a run another
        # process trains is that process's to finish
        if not isinstance(e, FolderBusy):
            drop_unstarted(out)
        if hc.mode == RunMode.MULTIRUN:
            print(f"skipped: {e}", file=sys.stderr)
            return float("nan")
        print(e, file=sys.stderr)
        sys.exit(2)
    except ConfigError as e:
        drop_unstarted(out)
        print(e, file=sys.stderr)
        sys.exit(2)


def check_out_dir_args(argv) -> None:
    """Hydra makes ``out_dir`` before ``main`` runs: an ``out_dir=`` that names a file (or
    lies under one) is refused here in one line, not in Hydra's traceback."""
    for arg in argv:
        if arg.startswith("out_dir="):
            check_out_dir(Path(arg.split("=", 1)[1].strip("'\"")))


if __name__ == "__main__":
    try:
        check_out_dir_args(sys.argv[1:])
    except ConfigError as e:
        print(e, file=sys.stderr)
        sys.exit(2)
    main()
