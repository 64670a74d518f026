import os
from pathlib import Path

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")

REPO = Path(__file__).resolve().parents[1]
ANIMALAI_CONFIGS = REPO.parent / "shared" / "animalai" / "configs"


@pytest.fixture
def animalai_configs() -> Path:
    if not ANIMALAI_CONFIGS.is_dir():
        pytest.skip("../shared/animalai/configs is not beside the checkout")
    return ANIMALAI_CONFIGS
