"""Genome-dependent parameters held as an abstract context parameter.

A trial runner reuses one built diagram for many genomes, so every genome-dependent value
lives in the context, never in the System. Each controller LeafSystem keeps one frozen
parameter dataclass there; reading it back costs one Python attribute look-up per callback.
"""

from pydrake.common.value import AbstractValue


class ParamsMixin:
    """Adds ``get_params`` / ``set_params`` around one abstract parameter."""

    def _declare_params(self, params) -> None:
        self._params_type = type(params)
        self._params_index = self.DeclareAbstractParameter(AbstractValue.Make(params))

    def get_params(self, context):
        return context.get_abstract_parameter(self._params_index).get_value()

    def set_params(self, context, params) -> None:
        if not isinstance(params, self._params_type):
            raise TypeError(f"expected {self._params_type.__name__}, got "
                            f"{type(params).__name__}")
        self._check_params(params)
        context.get_mutable_abstract_parameter(self._params_index).set_value(params)

    def _check_params(self, params) -> None:
        """Checks params against the system's port sizes; override where needed."""
