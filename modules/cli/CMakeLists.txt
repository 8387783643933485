# the dtes executable (added with the CLI)
