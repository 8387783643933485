# placeholder; the deployment module adds its library here
