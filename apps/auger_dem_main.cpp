// auger-dem: placeholder until the DEM engine lands.
int main() { return 1; }
