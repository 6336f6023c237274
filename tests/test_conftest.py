"""The test session's own configuration (tests/conftest.py)."""
import dolfinx.jit

from conftest import JIT_WAIT_S


def test_forms_compiled_by_another_worker_are_waited_for():
    """dolfinx reads the session's JIT wait (a TFM Jacobian takes longer than its 10 s default to
    compile while another worker waits for it)."""
    assert dolfinx.jit.get_parameters()["timeout"] == JIT_WAIT_S
    assert dolfinx.jit.DOLFINX_DEFAULT_JIT_PARAMETERS["timeout"][0] < JIT_WAIT_S
