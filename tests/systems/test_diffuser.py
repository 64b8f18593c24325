import numpy as np
import pytest

from nmcpg_drake.systems.diffuser import DiffuserParams, NeuromodulatorDiffuser

THRESHOLDS = (0.05, 0.10, -0.04, -0.08)
C = (1.0, -0.5, 2.0, 3.5)
EPS = 1e-9


def concentrations(y, **kwargs):
    dut = NeuromodulatorDiffuser(params=DiffuserParams(thresholds=THRESHOLDS, concentrations=C,
                                                       **kwargs))
    context = dut.CreateDefaultContext()
    dut.get_incline_reading_input_port().FixValue(context, [y])
    return dut.get_concentrations_output_port().Eval(context)


@pytest.mark.parametrize("y, on", [
    (0.0, (0, 0, 0, 0)),
    (0.05 - EPS, (0, 0, 0, 0)), (0.05, (0, 0, 0, 0)), (0.05 + EPS, (1, 0, 0, 0)),
    (0.10 - EPS, (1, 0, 0, 0)), (0.10, (1, 0, 0, 0)), (0.10 + EPS, (1, 1, 0, 0)),
    (0.9, (1, 1, 0, 0)),
    (-0.04 + EPS, (0, 0, 0, 0)), (-0.04, (0, 0, 0, 0)), (-0.04 - EPS, (0, 0, 1, 0)),
    (-0.08 + EPS, (0, 0, 1, 0)), (-0.08, (0, 0, 1, 0)), (-0.08 - EPS, (0, 0, 1, 1)),
    (-0.9, (0, 0, 1, 1)),
])
def test_truth_table(y, on):
    np.testing.assert_allclose(concentrations(y), np.array(on) * np.array(C))


def test_zero_thresholds_need_strict_sign():
    dut_params = dict(thresholds=(0.0, 0.0, 0.0, 0.0), concentrations=C)
    dut = NeuromodulatorDiffuser(params=DiffuserParams(**dut_params))
    context = dut.CreateDefaultContext()
    for y, on in ((0.0, (0, 0, 0, 0)), (EPS, (1, 1, 0, 0)), (-EPS, (0, 0, 1, 1))):
        dut.get_incline_reading_input_port().FixValue(context, [y])
        np.testing.assert_allclose(dut.get_concentrations_output_port().Eval(context),
                                   np.array(on) * np.array(C))


@pytest.mark.parametrize("k", range(4))
def test_knockout_removes_one_nm(k):
    knockout = tuple(i == k for i in range(4))
    for y in (0.5, -0.5):
        intact = concentrations(y)
        knocked = concentrations(y, knockout=knockout)
        expected = intact.copy()
        expected[k] = 0.0
        np.testing.assert_allclose(knocked, expected)


@pytest.mark.parametrize("changes, message", [
    (dict(thresholds=(1.5, 0.1, -0.1, -0.1)), r"theta_NM1 must be in \[0.0, 1.0\]"),
    (dict(thresholds=(0.1, 0.1, 0.1, -0.1)), r"theta_NM3 must be in \[-1.0, 0.0\]"),
    (dict(concentrations=(0, 0, 0, 4.5)), r"c_NM4 must be in \[-1.5, 4.0\]"),
    (dict(concentrations=(0, 0, 0)), "needs 4 values"),
])
def test_bad_params_raise(changes, message):
    values = dict(thresholds=THRESHOLDS, concentrations=C)
    values.update(changes)
    with pytest.raises(ValueError, match=message):
        DiffuserParams(**values)
