"""Electric motor (paper Table 3: 13 kW/kg, efficiency 0.96; one per rotor, geared to the drive shaft)."""

from ._converter import RatedConverter


class Motor(RatedConverter):
    """Electric machine(s) driving the shaft through the gearboxes (paper Fig. 6, Table 3).

    Loss model (per motor, see ``_converter``): ``loss = P_r (1-eta)/eta (a0 + a1 lam + a2 lam^2)``,
    ``lam = P_shaft / P_r``. The rotors turn at constant speed (paper Sec. III.A), so iron, windage and
    bearing losses are a fixed share ``a0`` of the rated loss and copper loss goes with torque^2, i.e.
    power^2 (``a2``). The configuration's default is ``a0 = 0``, ``a1 = 1`` (loss proportional to
    power: the Table 3 efficiency at every load, the paper's library; ``electrical.motor_*_loss_fraction``
    select the physical split). Efficiency = shaft / electrical input power,
    equal to the Table 3 value 0.96 at the rating. Mass = P_r / specific power (13 kW/kg), the rating
    being the design shaft power of the motor. The loss heat goes to the rotor's motor cooling loop.

    Options: ``num_nodes``; ``num_units`` (motors, one per rotor); ``rating_floor`` (kW).

    Inputs: ``shaft_power`` (kW, nn, total of all motors, >= 0); ``rated_power`` (kW, per motor);
    ``efficiency`` (-, at rating); ``specific_power`` (kW/kg); ``fixed_loss_fraction``,
    ``linear_loss_fraction`` (-).

    Outputs: ``electrical_power`` (kW, nn, AC power drawn from the drivers, total);
    ``heat_loss`` (kW, nn, total); ``heat_per_unit`` (kW, nn, per motor); ``load_fraction`` (-, nn);
    ``sizing_margin`` (-, nn, 1 - load_fraction);
    ``mass`` (lbm, all motors).
    """

    OUT = "shaft_power"
    IN = "electrical_power"
    OUT_DOC = "shaft power delivered by all motors"
    IN_DOC = "electrical (AC) power drawn by all motors"
