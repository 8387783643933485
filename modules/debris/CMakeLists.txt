# placeholder; the debris module adds its library here
