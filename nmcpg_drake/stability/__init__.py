"""Limit-cycle and stability analysis of the evolved gaits (beyond the study).

* :mod:`.limit_cycle`: Poincare return map, fixed point and Floquet multipliers of any
  Drake-simulated flow.
* :mod:`.gait_cycle`: the biped's gait as such a flow, sectioned at a foot's touchdown.
"""
