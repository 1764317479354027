add_dem_tool(granularSilo)
