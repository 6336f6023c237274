"""Long TFM validation runs (marker 'validate') run only when asked for with -m validate."""
from pathlib import Path

import pytest

HERE = Path(__file__).parent


def pytest_collection_modifyitems(config, items):
    if "validate" in (config.getoption("-m") or ""):
        return
    skip = pytest.mark.skip(reason="validation run: use `pytest -m validate` (make validate)")
    for item in items:
        if "validate" in item.keywords and HERE in Path(str(item.fspath)).parents:
            item.add_marker(skip)
