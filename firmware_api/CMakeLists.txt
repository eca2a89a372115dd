# firmware_api: targets are added as the part grows
