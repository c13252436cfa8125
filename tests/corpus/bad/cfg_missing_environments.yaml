name: no_environments
theta_max_deg: [1.0]
