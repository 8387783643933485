// Compiled into every program that links dtes::core from an installed DTES (dtesConfig.cmake adds it to the
// imported target's INTERFACE_SOURCES, with DTES_INSTALLED_DATA_DIR its install's share/dtes): io::data_file then
// finds the shipped tables of that install without DTES_DATA_DIR, wherever the program itself lives.
extern "C" const char* dtes_installed_data_dir() { return DTES_INSTALLED_DATA_DIR; }
