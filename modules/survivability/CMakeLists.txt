# placeholder; the survivability module adds its library here
