"""Single-spool turboshaft engine (paper Sec. III.A): cycle elements, the design (sizing) group
:class:`EngineDesign` and the off-design group :class:`EngineOffDesign`."""
from .combustor import Combustor
from .compressor import Compressor
from .compressor_map import CompressorMap
from .engine_design import EngineDesign
from .engine_off_design import DESIGN_INPUTS, DESIGN_SOURCES, EngineOffDesign, connect_design
from .engine_weight import EngineWeight
from .inlet import Inlet
from .load_match import LoadMatch
from .nozzle import Nozzle
from .shaft import Shaft
from .size_effect import SizeEffect
from .turbine import Turbine
from .turbine_map import TurbineMap

__all__ = ["Combustor", "Compressor", "CompressorMap", "EngineDesign", "EngineOffDesign", "EngineWeight",
           "Inlet", "LoadMatch", "Nozzle", "Shaft", "SizeEffect", "Turbine", "TurbineMap", "DESIGN_INPUTS",
           "DESIGN_SOURCES", "connect_design"]
