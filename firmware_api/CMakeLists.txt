# The firmware API target auger::fw is being built.
