# A ClusterIP Service in front of the Deployment's pods; an Ingress or a reverse proxy adds TLS and the limits of
# docs/deployment.md.
apiVersion: v1
kind: Service
metadata:
  name: rotor-service
  labels: {app.kubernetes.io/name: rotor-service}
spec:
  type: ClusterIP
  selector: {app.kubernetes.io/name: rotor-service}
  ports:
    - {name: http, port: 80, targetPort: http, protocol: TCP}
