"""The circuit's design switches, a typed config of their own beside the genes.

A separate module from ``genome`` so that Drake's typed YAML reader sees its fields' types
(``genome`` postpones its annotations)."""

import dataclasses


@dataclasses.dataclass(kw_only=True)
class DesignConfig:
    """The circuit's design switches (typed config): the genome's fields that no stage
    evolves (``design_choices``), held alike by every individual of a run
    (``EvolutionConfig.design``) and recorded beside the genes in a genome file (its
    ``design``). The defaults are the study's circuit. A ``Genome`` carries them as the
    fields the controller reads (``design_of``)."""

    receptor_site_34: int = 0  # R3 and R4 on: 0 the hips' synapses (the study's), 1 the
    #                            knees'
    hip_feedback_frame: int = 0  # the hip feedback's angle: 0 the thigh's to the waist (the
    #                              study's), 1 the thigh's to the vertical
    stance_feedback: int = 0  # 0 off (the study's), 1 on: stage 1 evolves the stance gains
    roll_feedback: int = 0  # 0 off (the study's), 1 on: stage 1 evolves the sway gains
    pitch_feedback: int = 0  # 0 off (the study's), 1 on: stage 1 evolves the torso's pitch
    #                          to the ankles; 2 also the waist's excess speed in the lean

    def validate(self) -> None:
        from .genome import Genome, GenomeError
        try:
            Genome(**self.record())
        except GenomeError as e:
            raise ValueError(f"design: {e}") from None

    def record(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def of(cls, genome) -> "DesignConfig":
        """A genome's design (a ``genome.Genome``'s)."""
        from .genome import design_of
        return cls(**design_of(genome))
