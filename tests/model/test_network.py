"""The CPG's connectivity as data: the hips' drive to a pitching torso and to a rolling one,
by hand."""

import numpy as np

from nmcpg_drake.model.genome import Genome
from nmcpg_drake.model.network import (CONNECTIVITY, HIP_L, HIP_R, ROLLING_TORSO_CONNECTIVITY,
                                       TORSO, ext, flex, weight_matrix)


def test_a_rolling_torso_is_driven_by_the_hips_once_a_stride():
    """Both hips inhibit a pitching torso alike (w_same ext->ext and flex->flex, w_cross
    ext->flex and flex->ext); a rolling one takes the right hip's through the other pair.
    With the legs in anti-phase (left extensor on and right flexor on, then the reverse)
    the pitching torso's extensor gets w_same + w_cross in both halves of the stride: no
    drive at the stride's frequency; the rolling torso's gets 2 w_same, then 2 w_cross."""
    values = Genome(w_hip_torso_same=2.5, w_hip_torso_cross=0.5).to_dict()
    pitching = weight_matrix(values, CONNECTIVITY)
    rolling = weight_matrix(values, ROLLING_TORSO_CONNECTIVITY)
    t_ext, t_flex = ext(TORSO), flex(TORSO)
    for w in (pitching, rolling):
        assert (w[t_ext, ext(HIP_L)], w[t_flex, flex(HIP_L)]) == (2.5, 2.5)
        assert (w[t_flex, ext(HIP_L)], w[t_ext, flex(HIP_L)]) == (0.5, 0.5)
    assert (pitching[t_ext, ext(HIP_R)], pitching[t_ext, flex(HIP_R)]) == (2.5, 0.5)
    assert (rolling[t_ext, ext(HIP_R)], rolling[t_ext, flex(HIP_R)]) == (0.5, 2.5)
    assert (rolling[t_flex, ext(HIP_R)], rolling[t_flex, flex(HIP_R)]) == (2.5, 0.5)
    # Only the torso's rows from the right hip differ.
    differ = np.argwhere(pitching != rolling)
    assert {tuple(d) for d in differ} == {(t_ext, ext(HIP_R)), (t_ext, flex(HIP_R)),
                                          (t_flex, ext(HIP_R)), (t_flex, flex(HIP_R))}
    y_first, y_second = np.zeros(14), np.zeros(14)
    y_first[[ext(HIP_L), flex(HIP_R)]] = 1.0
    y_second[[flex(HIP_L), ext(HIP_R)]] = 1.0
    halves = (y_first, y_second)
    np.testing.assert_allclose([(pitching @ y)[t_ext] for y in halves], [3.0, 3.0])
    np.testing.assert_allclose([(rolling @ y)[t_ext] for y in halves], [5.0, 1.0])
