# The DEM engine target auger::dem is being built.
