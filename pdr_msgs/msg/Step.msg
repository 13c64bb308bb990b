# A step with its estimated length: StepEvent plus the step-length estimator's output.
pdr_msgs/StepEvent event
float64 length               # [m] estimated step length
float64 length_variance      # [m^2]
