#!/bin/bash
# The kappa = 1e4 failures at eta = 70, I = 0.3 and 0.2: the same runs at half the time step (dt_fraction 0.01)
cd $HOME/.cache/cohesive-flows/campaign-src4
for I in 0.3 0.2; do
  OMP_NUM_THREADS=1 bin/yade -j 1 -n -x yade_scripts/plane_shear.py I=$I eta=70 kappa=1e4 n=1000 strain=2000 transient_strain=1 target_rel_error=0.02 target_error=0.005 max_steps=30000000 dt_fraction=0.01 out=$HOME/.cache/cohesive-flows/dtcheck/I${I}_eta70_dt0.01 > $HOME/.cache/cohesive-flows/dtcheck/I${I}_eta70_dt0.01.log 2>&1
done
