import pytest


@pytest.fixture(scope="session")
def model():
    from spine_model.model.parameters import resolve_model
    return resolve_model()


@pytest.fixture(scope="session")
def settings():
    from spine_model.mbs.simulate import SolverSettings
    return SolverSettings(end_time=0.3, step_size=1e-4, output_period=5e-4)


@pytest.fixture(scope="session")
def whiplash_8g5(model, settings):
    """The 8.5 g bench-top case at the production step size (shared by the findings tests)."""
    from spine_model.cases.whiplash import run_whiplash
    from spine_model.loading.pulses import triangular_pulse
    return run_whiplash(model, triangular_pulse(8.5, 105.0), settings, case="whiplash_8.5g_none")
