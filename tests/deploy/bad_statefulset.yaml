# A manifest the Kubernetes check must refuse (tests/CMakeLists.txt runs it with WILL_FAIL): a
# replica count and a port that are not numbers.
apiVersion: apps/v1
kind: StatefulSet
metadata: { name: broken }
spec:
  serviceName: broken
  replicas: "one"
  selector: { matchLabels: { app: broken } }
  template:
    metadata: { labels: { app: broken } }
    spec:
      containers:
        - name: broken
          ports: [{ containerPort: "grpc" }]
