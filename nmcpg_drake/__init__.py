"""nmcpg_drake: neuromodulated Matsuoka CPGs walking a Drake biped.

A rebuild, on Drake, of Ishiguro, Fujii and Eggenberger Hotz, "Neuromodulated Control of
Bipedal Locomotion Using a Polymorphic CPG Circuit" (Adaptive Behavior 11(1), 2003).
"""

__version__ = "0.1.0"
