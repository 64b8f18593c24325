"""What is simulated, as data: the biped, the terrains, the circuit's layout and the genome.

* :mod:`.biped`: the URDF in a ``MultibodyPlant``, its base joint and joint springs.
* :mod:`.terrain`: flat ground, slopes and compound courses as collision geometry.
* :mod:`.network`: oscillators, neurons, connectivity and receptors as tables.
* :mod:`.genome`: the evolved parameters with units and ranges, and their files.
* :mod:`.chromosome`: the evolved genes as bits (Gray code), for the genetic algorithm.
* :mod:`.numerics`: a trial's numerics, plant and controller, as the one record a genome
  file stores.

The lowest wing: nothing here imports from :mod:`nmcpg_drake.systems`,
:mod:`nmcpg_drake.evolve` or :mod:`nmcpg_drake.stability`.
"""
