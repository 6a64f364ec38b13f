# Batch runs: plans (subject x motion) jobs from a manifest, shards them, runs each job's
# steps as child processes of the CLI (so one job's failure or crash never touches another),
# and keeps content hashes so unchanged jobs are skipped.
mannequin_library(batch DEPS mannequin::core Threads::Threads)
