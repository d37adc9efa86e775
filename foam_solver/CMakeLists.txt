add_subdirectory(soilFoam)
