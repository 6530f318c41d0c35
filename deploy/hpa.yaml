# Scale on CPU: single-point requests are CPU-bound on the event loop and heavy ones in the workers, so CPU use
# relative to the request (one core) follows the load.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: rotor-service
  labels: {app.kubernetes.io/name: rotor-service}
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: rotor-service}
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
