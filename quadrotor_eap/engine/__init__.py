"""Turboshaft engine (paper Sec. III.A: single spool; or a free power turbine, issue 16): cycle
elements, the design (sizing) group :class:`EngineDesign` and the off-design group
:class:`EngineOffDesign` (part power from the component maps in ``maps/``)."""

from .combustor import Combustor
from .compressor import Compressor
from .compressor_map import CompressorMap
from .engine_design import EngineDesign
from .engine_off_design import (
    DESIGN_INPUTS,
    DESIGN_INPUTS_BY_ARCH,
    DESIGN_SOURCES,
    DESIGN_SOURCES_BY_ARCH,
    EngineOffDesign,
    connect_design,
)
from .engine_weight import EngineWeight
from .flow_match import FlowMatch
from .inlet import Inlet
from .interstage import InterstagePressure
from .load_match import LoadMatch
from .nozzle import Nozzle
from .shaft import Shaft
from .size_effect import SizeEffect
from .spool_balance import SpoolBalance
from .turbine import Turbine
from .turbine_map import TurbineMap

__all__ = [
    "Combustor",
    "Compressor",
    "CompressorMap",
    "EngineDesign",
    "EngineOffDesign",
    "EngineWeight",
    "FlowMatch",
    "Inlet",
    "InterstagePressure",
    "LoadMatch",
    "Nozzle",
    "Shaft",
    "SizeEffect",
    "SpoolBalance",
    "Turbine",
    "TurbineMap",
    "DESIGN_INPUTS",
    "DESIGN_INPUTS_BY_ARCH",
    "DESIGN_SOURCES",
    "DESIGN_SOURCES_BY_ARCH",
    "connect_design",
]
