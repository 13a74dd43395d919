"""The population of an evolutionary run and its configuration (Revolve's
``pyrevolve/evolution/population``)."""

from .population import BatchEvaluator, EvaluationResult, Population, canonical_order
from .population_config import PopulationConfig, is_generational

__all__ = [
    "BatchEvaluator",
    "EvaluationResult",
    "Population",
    "PopulationConfig",
    "canonical_order",
    "is_generational",
]
