# logger: targets are added as the part grows
