"""HTTP plumbing below the routers: the lean route class, request middleware and metrics."""
