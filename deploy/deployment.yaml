# The rotor service on Kubernetes: the image of the Dockerfile (`docker build -t rotor-service:0.1.0 .`, pushed
# where the cluster pulls from), stateless, scaled by the HorizontalPodAutoscaler of hpa.yaml.
# Every number below is derived from the service's settings in docs/deployment.md; tests/test_deploy.py checks
# them against service/config.py. Change a ROTOR_ setting here and the test names what must follow.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: rotor-service
  labels: {app.kubernetes.io/name: rotor-service}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: rotor-service}
  strategy:
    type: RollingUpdate
    rollingUpdate: {maxSurge: 1, maxUnavailable: 0}
  template:
    metadata:
      labels: {app.kubernetes.io/name: rotor-service}
    spec:
      # drain (ROTOR_DRAIN_SECONDS 5) + settle (1) + graceful (ROTOR_GRACEFUL_SHUTDOWN_SECONDS 20)
      # + stopping the heavy-request workers (up to 10): 36, rounded up
      terminationGracePeriodSeconds: 40
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: rotor-service
          image: rotor-service:0.1.0
          ports:
            - {name: http, containerPort: 8000, protocol: TCP}
          env:
            - {name: ROTOR_HOST, value: "0.0.0.0"}
            - {name: ROTOR_PORT, value: "8000"}
            # longer than the readiness probe takes to see the drain (period 2 s x 1 failure), and than
            # endpoint removal takes to reach the nodes' proxies
            - {name: ROTOR_DRAIN_SECONDS, value: "5"}
            - {name: MPLCONFIGDIR, value: /tmp/matplotlib}  # the root file system is read-only
          resources:
            # request: the idle process (200 Mi) + 2 idle heavy-request workers (110 Mi each) + the heaviest
            # single request (420 Mi); one core for the event loop
            requests: {cpu: "1", memory: 840Mi}
            # limit: the idle process + ROTOR_HEAVY_WORKERS x (idle worker 110 Mi + ROTOR_HEAVY_MEMORY_BYTES 1 Gi)
            # + ROTOR_LIMIT_CONCURRENCY (128) x 2 x ROTOR_MAX_BODY_BYTES (1 Mi); the event loop's core and one per
            # heavy-request worker
            limits: {cpu: "3", memory: 2724Mi}
          startupProbe:
            httpGet: {path: /livez, port: http}
            periodSeconds: 1
            failureThreshold: 30
          livenessProbe:
            httpGet: {path: /livez, port: http}
            periodSeconds: 10
            timeoutSeconds: 2
            failureThreshold: 3
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 2
            timeoutSeconds: 2
            failureThreshold: 1
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: tmp, mountPath: /tmp}  # the heavy workers' forkserver socket, matplotlib's cache
      volumes:
        - name: tmp
          emptyDir: {sizeLimit: 64Mi}
