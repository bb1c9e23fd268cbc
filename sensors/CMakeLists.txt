# Sensor-model plugins: one folder and one line each (docs/design.md §3).
dsc_add_plugin(NAME sonar_cone SOURCES sonar_cone/sonar_cone.cpp)
dsc_add_plugin(NAME laser_beam SOURCES laser_beam/laser_beam.cpp)
