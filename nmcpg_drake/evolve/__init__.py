"""Evolution of the genome (SPEC section 6).

* :mod:`.evaluation`: fitness tasks and their evaluators (a local process pool or Dask).
* :mod:`.evolution`: the binary genetic algorithm, stage 1 and stage 2, checkpointed.
* :mod:`.refine`: CMA-ES refinement of an evolved genome (ours, beyond the study).
"""
