# A split render as a Kubernetes Indexed Job, and its merge.
#
#   kubectl apply -f render-indexed-job.yaml
#   kubectl wait --for=condition=complete job/fabricgen-merge --timeout=24h
#
# What it assumes: an image with fabricgen on its PATH (Dockerfile beside
# this file: `docker build -f examples/kubernetes/Dockerfile -t fabricgen:0.1.0 .`
# at the repository root) and a ReadWriteMany volume `fabricgen-data` that
# holds the scene under /data/scene/ (with its meshes and textures) and
# receives /data/parts/ and /data/image.exr.
#
# The render Job runs `completions` pods with JOB_COMPLETION_INDEX = 0 ..
# completions−1; each renders `--pass auto`: the (index+1)-th share of
# every pixel's samples. Kubernetes does not tell a pod how many
# completions there are, so FABRICGEN_TASK_COUNT must equal `completions`
# (fabricgen refuses an index beyond it). A pod that is evicted or
# preempted gets SIGTERM first: fabricgen finishes the samples in flight,
# writes its part with the samples done and exits 143; with a checkpoint
# every 10 minutes even a SIGKILL loses at most that much. Its replacement
# (the same index) continues the part with --resume.
#
# The merge Job waits (init container) until the render Job is complete,
# then merges the parts: the image is the one a single render gives, bit
# for bit. Its service account may only read Jobs in this namespace.
apiVersion: batch/v1
kind: Job
metadata:
  name: fabricgen-render
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 12
  template:
    spec:
      restartPolicy: OnFailure
      terminationGracePeriodSeconds: 120
      containers:
        - name: render
          image: fabricgen:0.1.0
          env:
            - name: FABRICGEN_TASK_COUNT
              value: "4" # must equal spec.completions
          command: ["/bin/sh", "-c"]
          args:
            - |
              set -eu
              mkdir -p /data/parts
              part=/data/parts/part-$JOB_COMPLETION_INDEX.exr
              resume=""
              if [ -f "$part" ]; then resume="--resume $part"; fi
              exec fabricgen render /data/scene/scene.xml --pass auto -q \
                --checkpoint-every 10 $resume -o "$part"
          resources:
            requests:
              cpu: "8"
              memory: 8Gi
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: fabricgen-data
---
apiVersion: v1
kind: ServiceAccount
metadata:
  name: fabricgen-merge
---
apiVersion: rbac.authorization.k8s.io/v1
kind: Role
metadata:
  name: fabricgen-read-jobs
rules:
  - apiGroups: ["batch"]
    resources: ["jobs"]
    verbs: ["get", "list", "watch"]
---
apiVersion: rbac.authorization.k8s.io/v1
kind: RoleBinding
metadata:
  name: fabricgen-merge-reads-jobs
subjects:
  - kind: ServiceAccount
    name: fabricgen-merge
roleRef:
  apiGroup: rbac.authorization.k8s.io
  kind: Role
  name: fabricgen-read-jobs
---
apiVersion: batch/v1
kind: Job
metadata:
  name: fabricgen-merge
spec:
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      serviceAccountName: fabricgen-merge
      initContainers:
        - name: wait-for-render
          image: bitnami/kubectl:1.30
          command:
            - kubectl
            - wait
            - --for=condition=complete
            - job/fabricgen-render
            - --timeout=24h
      containers:
        - name: merge
          image: fabricgen:0.1.0
          command: ["/bin/sh", "-c"]
          args:
            - exec fabricgen merge /data/parts/part-*.exr -o /data/image.exr
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: fabricgen-data
