"""Display-free tools: gesture trajectories and the model run behind
``padlab simulate``."""
