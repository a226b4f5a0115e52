// cfplan view: element names on hover. The pointer's ray is cast against both parts' faces,
// edges and vertices; a vertex or an edge near the ray and not hidden behind a face wins over
// the face it bounds, so the tooltip names the element under the pointer: `B.f3`, `A.e7`, `A.v2`.
'use strict';
(function (V) {
  const THREE = V.THREE;

  // Picks among `parts` (from buildPart) with `camera` at canvas pixel (x, y).
  function makePicker(canvas, camera, parts) {
    const raycaster = new THREE.Raycaster();
    const ndc = new THREE.Vector2();

    function pickAt(x, y) {
      const rect = canvas.getBoundingClientRect();
      ndc.set((x / rect.width) * 2 - 1, -(y / rect.height) * 2 + 1);
      raycaster.setFromCamera(ndc, camera);
      // Thresholds of a few pixels at the distance of the scene.
      const pixel = pixelSize(camera, rect.height, parts);
      raycaster.params.Line.threshold = 3 * pixel;
      raycaster.params.Points.threshold = 5 * pixel;
      const slack = 6 * pixel;
      let best = null;
      for (const part of parts) {
        if (!part.group.visible) continue;
        const pick = pickOnPart(part, slack);
        const nearer = pick && (!best || pick.distance < best.distance - slack ||
          (pick.distance <= best.distance + slack && pick.rank < best.rank));
        if (nearer) best = pick;
      }
      if (best) best.name = V.elementName(best.part, best.kind, best.index);
      return best;
    }

    // The vertex, else the edge, else the face of `part` under the ray; a vertex or an edge
    // behind the face the ray meets first does not count.
    function pickOnPart(part, slack) {
      const face = raycaster.intersectObject(part.mesh, false)[0];
      const limit = face ? face.distance + slack : Infinity;
      const ray = raycaster.ray;
      const offRay = (hit) => hit.point.distanceTo(ray.closestPointToPoint(hit.point, new THREE.Vector3()));
      const closest = (hits) => hits.filter((h) => h.distance <= limit)
        .sort((a, b) => offRay(a) - offRay(b))[0];
      const vertex = closest(raycaster.intersectObject(part.points, false));
      if (vertex) return { part: part.name, kind: 'vertex', index: vertex.index, distance: vertex.distance, rank: 0 };
      const edge = closest(raycaster.intersectObject(part.edges, false));
      if (edge) {
        return { part: part.name, kind: 'edge', index: Math.floor(edge.index / 2), distance: edge.distance,
          rank: 1 };
      }
      if (!face) return null;
      const f = part.mesh.geometry.userData.triangleFace[face.faceIndex];
      return { part: part.name, kind: 'face', index: f, distance: face.distance, rank: 2 };
    }

    return { pickAt };
  }

  // World length of one screen pixel at the distance of the parts' centre.
  function pixelSize(camera, heightPixels, parts) {
    const centre = new THREE.Vector3();
    new THREE.Box3().setFromObject(parts[parts.length - 1].group).getCenter(centre);
    const distance = camera.position.distanceTo(centre);
    return (2 * distance * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2)) / heightPixels;
  }

  // Shows the picked element's name beside the pointer.
  function attachTooltip(canvas, tooltip, picker, describe) {
    canvas.addEventListener('pointermove', (event) => {
      const rect = canvas.getBoundingClientRect();
      const x = event.clientX - rect.left;
      const y = event.clientY - rect.top;
      const pick = picker.pickAt(x, y);
      if (!pick) {
        tooltip.hidden = true;
        return;
      }
      tooltip.hidden = false;
      tooltip.textContent = describe(pick);
      tooltip.style.left = x + 14 + 'px';
      tooltip.style.top = y + 10 + 'px';
    });
    canvas.addEventListener('pointerleave', () => { tooltip.hidden = true; });
  }

  V.makePicker = makePicker;
  V.attachTooltip = attachTooltip;
})(CfplanView);
