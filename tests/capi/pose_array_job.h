/* The work of a client that has its own tracker and never calls a vision function: a
 * demonstration from pose arrays, its key poses ranked, and the part's path planned
 * through a scene made of meshes from arrays (no file read). Shared by capi_lean (which
 * checks what that work maps) and bench/startup_client.c (which times it). */
#ifndef DP_POSE_ARRAY_JOB_H
#define DP_POSE_ARRAY_JOB_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "demoplan.h"

/* A box of side `side` centred on the origin: 8 vertices, 12 triangles. */
static void dp_job_box(double side, double vertices[24], uint32_t indices[36]) {
  static const uint32_t faces[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                     2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3};
  int i;
  for (i = 0; i < 8; ++i) {
    vertices[3 * i + 0] = ((i & 1) ^ ((i >> 1) & 1) ? 0.5 : -0.5) * side;
    vertices[3 * i + 1] = (i & 2 ? 0.5 : -0.5) * side;
    vertices[3 * i + 2] = (i & 4 ? 0.5 : -0.5) * side;
  }
  for (i = 0; i < 36; ++i) indices[i] = faces[i];
}

/* Ranks a 40-pose demonstration and plans the part from its first pose to its last one
 * guided by it. Returns 0 when the path is solved; else prints why. */
static int dp_job_rank_and_plan(void) {
  double poses[40 * 7], vertices[24], lo[3] = {-0.2, -0.2, -0.2}, hi[3] = {0.6, 0.2, 0.2};
  const double far_away[7] = {0, 0.15, 0.15, 1, 0, 0, 0};
  uint32_t indices[36];
  dp_demo *demo = NULL;
  dp_ranking *ranking = NULL;
  dp_mesh *wall = NULL, *part = NULL;
  dp_scene *scene = NULL;
  dp_path *path = NULL;
  dp_plan_def def;
  int i, failed = 1;
  for (i = 0; i < 40; ++i) {
    const double yaw = atan((i - 25) / 3.0);
    double *p = poses + 7 * i;
    p[0] = 0.01 * i;
    p[1] = p[2] = 0.0;
    p[3] = cos(yaw / 2);
    p[4] = p[5] = 0.0;
    p[6] = sin(yaw / 2);
  }
  dp_job_box(0.05, vertices, indices);
  dp_plan_def_init(&def);
  def.seed = 1;
  if (dp_demo_from_poses(poses, NULL, 40, &demo) != DP_OK ||
      dp_demo_rank(demo, NULL, &ranking) != DP_OK ||
      dp_mesh_from_arrays(vertices, 8, indices, 12, &wall) != DP_OK ||
      dp_mesh_from_arrays(vertices, 8, indices, 12, &part) != DP_OK ||
      dp_scene_create(NULL, &scene) != DP_OK ||
      dp_scene_add_obstacle(scene, "post", wall, far_away) != DP_OK ||
      dp_scene_set_object(scene, "part", part, NULL) != DP_OK ||
      dp_scene_set_start(scene, poses) != DP_OK ||
      dp_scene_set_goal(scene, poses + 39 * 7) != DP_OK ||
      dp_scene_set_bounds(scene, lo, hi) != DP_OK || dp_scene_commit(scene) != DP_OK ||
      dp_plan_object(scene, demo, &def, &path) != DP_OK) {
    fprintf(stderr, "pose-array job failed: %s\n", dp_last_error());
  } else if (dp_path_status(path) != DP_PLAN_SOLVED) {
    fprintf(stderr, "pose-array job: path not solved: %s\n", dp_path_message(path));
  } else {
    failed = 0;
  }
  dp_path_destroy(path);
  dp_scene_destroy(scene);
  dp_mesh_destroy(part);
  dp_mesh_destroy(wall);
  dp_ranking_destroy(ranking);
  dp_demo_destroy(demo);
  return failed;
}

#endif
