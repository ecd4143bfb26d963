# sphd on Kubernetes (docs/operations.md, "Kubernetes"): one daemon that owns one GPU, its queue
# and job folders on a PersistentVolumeClaim, gRPC and the HTTP API (with the dashboard) behind
# one Service, the token from a Secret, probes on the gRPC health service.
#   kubectl create secret generic sphd-token --from-literal=token="$(head -c 32 /dev/urandom | base64)"
#   kubectl apply -f deploy/kubernetes/sphd.yaml
# The image: deploy/container/build-image (sphd, sphctl and the dashboard, user 10001), pushed to
# a registry the cluster pulls from as sphd:0.1.0. tests/run checks this file against the
# Kubernetes API schemas.
apiVersion: v1
kind: ConfigMap
metadata:
  name: sphd
  labels: { app.kubernetes.io/name: sphd }
data:
  sphd.yaml: |
    # Listening on the pod's addresses needs a token: SPHD_TOKEN, from the Secret.
    listen: 0.0.0.0:50051
    http_listen: 0.0.0.0:8080
    data_dir: /var/lib/sphd
    checkpoint_interval_s: 60
    max_queued: 1000
---
apiVersion: v1
kind: Service
metadata:
  name: sphd
  labels: { app.kubernetes.io/name: sphd }
spec:
  selector: { app.kubernetes.io/name: sphd }
  ports:
    - { name: grpc, port: 50051, targetPort: grpc, protocol: TCP, appProtocol: grpc }
    - { name: http, port: 8080, targetPort: http, protocol: TCP, appProtocol: http }
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: sphd
  labels: { app.kubernetes.io/name: sphd }
spec:
  serviceName: sphd
  replicas: 1                   # one daemon per queue: jobs.db is SQLite on its own volume
  selector:
    matchLabels: { app.kubernetes.io/name: sphd }
  template:
    metadata:
      labels: { app.kubernetes.io/name: sphd }
    spec:
      # SIGTERM: running jobs write their checkpoints and stay queued; the next pod resumes them.
      terminationGracePeriodSeconds: 120
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile: { type: RuntimeDefault }
      containers:
        - name: sphd
          image: sphd:0.1.0
          args: ["--config", "/etc/sphd/sphd.yaml"]
          env:
            - name: SPHD_TOKEN
              valueFrom:
                secretKeyRef: { name: sphd-token, key: token }
          ports:
            - { name: grpc, containerPort: 50051 }
            - { name: http, containerPort: 8080 }
          resources:
            requests: { cpu: "4", memory: 16Gi }
            limits: { nvidia.com/gpu: 1, memory: 64Gi }
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: { drop: [ALL] }
          volumeMounts:
            - { name: data, mountPath: /var/lib/sphd }
            - { name: config, mountPath: /etc/sphd, readOnly: true }
            - { name: tmp, mountPath: /tmp }
          # The gRPC health service answers without a token, by the service's name.
          startupProbe:
            grpc: { port: 50051, service: sph.v1.SimulationService }
            periodSeconds: 2
            failureThreshold: 60
          readinessProbe:
            grpc: { port: 50051, service: sph.v1.SimulationService }
            periodSeconds: 10
          livenessProbe:
            grpc: { port: 50051 }
            periodSeconds: 20
            failureThreshold: 3
      volumes:
        - name: config
          configMap: { name: sphd }
        - name: tmp
          emptyDir: {}
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: [ReadWriteOnce]
        resources:
          requests: { storage: 200Gi }   # frames of long runs: a Y-junction run writes about 1 GB
