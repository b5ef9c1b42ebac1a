# OrthoGait on Kubernetes with Redis beside it, Pod Security Standards "restricted" level: jobs go
# through Redis (--job-store), so any replica answers any job and the Service balances freely (no
# session affinity). Redis keeps only finished results for --job-ttl-s, so it runs without
# persistence; a Redis restart fails nothing but the jobs in flight (their polls answer 503 until
# it is back, then the leases lapse and the jobs end failed with the reason).
# Replace REGISTRY and VERSION with the registry and the release tag of the image (Dockerfile).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: orthogait
  labels: {app: orthogait}
spec:
  replicas: 2
  selector:
    matchLabels: {app: orthogait}
  template:
    metadata:
      labels: {app: orthogait}
    spec:
      automountServiceAccountToken: false
      # Longer than --deadline-s (30 s): SIGTERM lets accepted analyses finish.
      terminationGracePeriodSeconds: 40
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: orthogait
          image: REGISTRY/orthogait:VERSION
          imagePullPolicy: IfNotPresent
          args: ["--job-store", "redis://orthogait-redis:6379", "--job-lease-s", "10"]
          ports:
            - {containerPort: 8080, name: http}
          # The compute threads follow the CPU limit (the cgroup quota) when --threads is absent.
          resources:
            requests: {cpu: "2", memory: 256Mi}
            limits: {cpu: "2", memory: 1Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: tmp, mountPath: /tmp}
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            failureThreshold: 3
      volumes:
        - name: tmp
          emptyDir: {sizeLimit: 16Mi}
---
apiVersion: v1
kind: Service
metadata:
  name: orthogait
  labels: {app: orthogait}
spec:
  selector: {app: orthogait}
  sessionAffinity: None
  ports:
    - {port: 80, targetPort: http, name: http}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: orthogait
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: orthogait}
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: orthogait-redis
  labels: {app: orthogait-redis}
spec:
  replicas: 1
  selector:
    matchLabels: {app: orthogait-redis}
  template:
    metadata:
      labels: {app: orthogait-redis}
    spec:
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 999
        runAsGroup: 999
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: redis
          image: REGISTRY/redis:7-bookworm
          imagePullPolicy: IfNotPresent
          args: ["--save", "", "--appendonly", "no", "--maxmemory", "200mb",
                 "--maxmemory-policy", "volatile-ttl"]
          ports:
            - {containerPort: 6379, name: redis}
          resources:
            requests: {cpu: 100m, memory: 128Mi}
            limits: {cpu: 500m, memory: 256Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: data, mountPath: /data}
          readinessProbe:
            tcpSocket: {port: redis}
            periodSeconds: 5
          livenessProbe:
            exec: {command: ["redis-cli", "ping"]}
            periodSeconds: 10
      volumes:
        - name: data
          emptyDir: {sizeLimit: 64Mi}
---
apiVersion: v1
kind: Service
metadata:
  name: orthogait-redis
  labels: {app: orthogait-redis}
spec:
  selector: {app: orthogait-redis}
  ports:
    - {port: 6379, targetPort: redis, name: redis}
