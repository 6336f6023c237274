"""The test session's own configuration (tests/conftest.py)."""
import json
import os
from pathlib import Path

import dolfinx.jit


def test_forms_compiled_by_another_worker_are_waited_for():
    """dolfinx reads the session's JIT wait from its configuration folder, longer than dolfinx's
    10 s default (a TFM Jacobian takes longer than that to compile while another worker waits)."""
    config = Path(os.environ["XDG_CONFIG_HOME"]) / "dolfinx" / "dolfinx_jit_parameters.json"
    wait = json.loads(config.read_text())["timeout"]
    assert dolfinx.jit.get_parameters()["timeout"] == wait
    assert wait > dolfinx.jit.DOLFINX_DEFAULT_JIT_PARAMETERS["timeout"][0]
