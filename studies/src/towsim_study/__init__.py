"""Studies of the towsim FMU on Dask: uncertainty bands and scenario batteries (`towsim-study`)."""
