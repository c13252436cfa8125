name: environments_empty
theta_max_deg: [1.0]
environments: []
