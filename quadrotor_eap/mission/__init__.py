"""mission: Table 1 profile, segment energy accounting, energy storage balance and range."""

from quadrotor_eap.mission.profile import NODE_NAMES, MissionNode, MissionProfile, Segment, build_profile
from quadrotor_eap.mission.range import Range
from quadrotor_eap.mission.segment_energy import SegmentEnergy
from quadrotor_eap.mission.storage_balance import EnergyStorageBalance, battery_accounting_efficiency
from quadrotor_eap.mission.storage_mass import EnergyStorageMass

__all__ = [
    "NODE_NAMES",
    "MissionNode",
    "MissionProfile",
    "Segment",
    "build_profile",
    "Range",
    "SegmentEnergy",
    "EnergyStorageBalance",
    "EnergyStorageMass",
    "battery_accounting_efficiency",
]
