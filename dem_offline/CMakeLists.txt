# dem_offline: targets are added as the part grows
