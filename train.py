"""Entry point for training runs.

The Hydra-configured runner (``python train.py domain=... progression=...``) arrives
with the training issue; until then this placeholder says so and exits cleanly.
"""

import sys

if __name__ == "__main__":
    print("train.py: the Hydra training runner is not built yet (see the training issue). "
          "The framework (curriculum/) and the domains (envs/) are usable from Python; "
          "`make test` checks them.")
    sys.exit(0)
