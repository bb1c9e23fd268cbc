# Sensor-model plugins: one folder and one line each (DESIGN §3).
