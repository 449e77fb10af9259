"""SAE J211 CFC filter: unit DC gain, zero phase, the CFC attenuation corridor."""
import numpy as np
import pytest

from spine_model.loading.signals import SignalError, cfc_filter, uniform_step


def _gain(frequency_hz, cfc, dt=1e-4, duration=2.0):
    t = np.arange(0.0, duration, dt)
    signal = np.sin(2 * np.pi * frequency_hz * t)
    filtered = cfc_filter(signal, dt, cfc)
    middle = slice(len(t) // 4, 3 * len(t) // 4)  # away from the ends
    return np.std(filtered[middle]) / np.std(signal[middle]), signal[middle], filtered[middle]


def test_constant_and_ramp_pass_unchanged():
    dt = 5e-4
    assert np.allclose(cfc_filter(np.full(200, 3.2), dt, 60), 3.2, atol=1e-12)
    ramp = np.linspace(0.0, 1.0, 400)
    assert np.allclose(cfc_filter(ramp, dt, 60)[50:-50], ramp[50:-50], atol=1e-6)


def test_passband_and_stopband_of_cfc60():
    # SAE J211-1 CFC 60 corridor: flat (+0.5 / -1 dB) to 60 Hz, -3 dB near 100 Hz, strong above
    assert _gain(10.0, 60)[0] == pytest.approx(1.0, abs=0.02)
    assert 0.89 < _gain(60.0, 60)[0] < 1.06
    assert 0.6 < _gain(100.0, 60)[0] < 0.8
    assert _gain(400.0, 60)[0] < 0.05


def test_zero_phase():
    _, signal, filtered = _gain(20.0, 60)
    lag = np.argmax(np.correlate(filtered, signal, mode="full")) - (len(signal) - 1)
    assert lag == 0


def test_bad_input_is_rejected():
    with pytest.raises(SignalError, match="non-finite"):
        cfc_filter([0.0, np.nan, 1.0, 2.0], 1e-3, 60)
    with pytest.raises(SignalError, match="sampling rate"):
        cfc_filter(np.zeros(10), 1e-2, 60)
    with pytest.raises(SignalError, match="not uniform"):
        uniform_step([0.0, 1.0, 3.0])
