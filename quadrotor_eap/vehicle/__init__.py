"""vehicle: rotor power (momentum theory, calibrated efficiency factor) and the mission power demand."""
from quadrotor_eap.vehicle.power_demand import PowerDemand
from quadrotor_eap.vehicle.rotor import RotorCalibration, RotorPower, calibration_conditions, rotor_disk_area

__all__ = ["PowerDemand", "RotorPower", "RotorCalibration", "calibration_conditions", "rotor_disk_area"]
