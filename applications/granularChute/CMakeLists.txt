add_dem_tool(granularChute)
