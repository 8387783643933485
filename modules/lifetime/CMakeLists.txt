# placeholder; the lifetime module adds its library here
