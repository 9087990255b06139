import shutil
from pathlib import Path

import pytest

CASES = Path(__file__).resolve().parents[2] / "r-test-cases"


@pytest.fixture
def case(tmp_path):
    """Copy a case folder of r-test-cases into tmp_path; returns a function name -> input path."""
    def copy(relative: str) -> Path:
        src = CASES / relative
        dest = tmp_path / src.parent.name
        shutil.copytree(src.parent, dest, dirs_exist_ok=True)
        return dest / src.name
    return copy
