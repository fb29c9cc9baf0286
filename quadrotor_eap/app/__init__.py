"""The application layer: running designs (``runner``, ``result``, ``checks``), sweeps and their
driver (``sweep``), the studies (``studies``, ``envelope``, ``grid``, ``conventions``,
``assumptions``, ``hx_sizing``, ``dynamic_study``), the optimization (``optimization``), figures,
the README report, MPI case distribution (``parallel``) and the command line (``cli``).

The physics library (``quadrotor_eap.engine``, ``electrical``, ``tms``, ``vehicle``, ``mission``,
``drivetrain``, ``dynamic``, ``properties``, ``system``, ``config`` ...) never imports this package
(checked by ``lint-imports``, the ``[tool.importlinter]`` contracts of ``pyproject.toml``).
"""
