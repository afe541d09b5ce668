# Verification: a fluid column at rest in a box container under gravity (rho = g = H = 1).
# Exact: v = 0, p = rho g (H - z). Particles are the nodes of a brick mesh (faces included),
# so the free surface is the top node layer at z = H and the walls carry node layers.
case:
  name: hydrostatic
  description: Fluid column of height H at rest under gravity in a free-slip box container
scene:
  blocks:
    column:
      shape: box
      min: [0, 0, 0]
      max: [0.5, 0.2, 1.0]
      spacing: 0.05          # 20 cells over the height (21 node layers)
      placement: nodes
material:
  density: 1.0
  viscosity: 0.01
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]            # linear shape functions (the paper's range 1.4-1.8)
  quadratic_dilation: [2.2, 2.2, 2.2]  # the quadratic Laplacian needs three layers below the surface
  neighbour_skin: 0.05                 # the column hardly moves: short lists, cheap operators
time:
  end_time: 10.0             # 10 sqrt(H/g)
  dt: 0.01
  step_control: adaptive
  safety: 0.5
  max_dt: 0.1
modules:
  walls:
    surfaces:
      tank: {type: box, min: [0, 0, 0], max: [0.5, 0.2, 2.0], boundary: free_slip}
  gravity:
    acceleration: [0, 0, -1]
  incompressible:
    voronoi_volume_metric: true   # the volume drift the driver checks
  hydrostatic_reference:
    height: 1.0
output:
  interval: 1.0
