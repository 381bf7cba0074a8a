import pytest


@pytest.fixture
def cli(run_cli):
    """``gaitforge(*args, timeout=300, check=False)``: the real CLI in a process of its own (``cli_process``)."""
    return run_cli
