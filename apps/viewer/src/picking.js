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
      let best = null;
      for (const part of parts) {
        if (!part.group.visible) continue;
        const face = raycaster.intersectObject(part.mesh, false)[0];
        const faceDistance = face ? face.distance : Infinity;
        const candidates = [];
        if (face) {
          const f = part.mesh.geometry.userData.triangleFace[face.faceIndex];
          candidates.push({ kind: 'face', index: f, distance: face.distance, rank: 2 });
        }
        const slack = 2 * raycaster.params.Line.threshold;
        for (const hit of raycaster.intersectObject(part.edges, false)) {
          if (hit.distance > faceDistance + slack) continue;
          candidates.push({ kind: 'edge', index: Math.floor(hit.index / 2), distance: hit.distance,
            rank: 1, off: hit.point.distanceTo(closestOnRay(raycaster.ray, hit.point)) });
        }
        for (const hit of raycaster.intersectObject(part.points, false)) {
          if (hit.distance > faceDistance + slack) continue;
          candidates.push({ kind: 'vertex', index: hit.index, distance: hit.distance, rank: 0,
            off: hit.distanceToRay });
        }
        candidates.sort((a, b) => a.rank - b.rank || (a.off || 0) - (b.off || 0));
        const pick = candidates[0];
        if (pick && (!best || pickDistance(pick) < pickDistance(best) - slack ||
            (Math.abs(pickDistance(pick) - pickDistance(best)) <= slack && pick.rank < best.rank))) {
          best = Object.assign({ part: part.name }, pick);
        }
      }
      if (!best) return null;
      best.name = V.elementName(best.part, best.kind, best.index);
      return best;
    }

    function pickDistance(pick) {
      return pick.distance;
    }

    function closestOnRay(ray, point) {
      return ray.closestPointToPoint(point, new THREE.Vector3());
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
