"""Running a campaign: what each run is doing (status), progress lines for make (progress), finished runs copied
for committing (collect), the wall time on C cores from measured costs (cluster_estimate)."""
