"""Data files (NPSS-syntax heat-exchanger maps, coolant property tables) installed as
``quadrotor_eap.maps``. Locate a file with :func:`quadrotor_eap.maps_path`."""
