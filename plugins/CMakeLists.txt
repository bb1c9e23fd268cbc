# Indicator plugins: one folder and one line each (DESIGN §4).
dsc_add_plugin(NAME total SOURCES total/total.cpp)
