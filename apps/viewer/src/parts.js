// cfplan view: the two parts drawn from the scene's exact faces (each face's triangulation by
// the library), their edges and vertices for picking, the highlight of a CF's elements, and
// the ghosts of A at samples (one InstancedMesh).
'use strict';
(function (V) {
  const THREE = V.THREE;

  // Non-indexed triangle geometry of the given faces, with the face of every triangle.
  function facesGeometry(part, faceIndices) {
    const positions = [];
    const normals = [];
    const triangleFace = [];
    for (const f of faceIndices) {
      const tris = part.faces[f];
      const n = part.normals.slice(3 * f, 3 * f + 3);
      for (let i = 0; i < tris.length; ++i) {
        const v = tris[i];
        positions.push(part.vertices[3 * v], part.vertices[3 * v + 1], part.vertices[3 * v + 2]);
        normals.push(n[0], n[1], n[2]);
        if (i % 3 === 0) triangleFace.push(f);
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    geometry.setAttribute('normal', new THREE.Float32BufferAttribute(normals, 3));
    geometry.userData.triangleFace = triangleFace;
    return geometry;
  }

  function edgesGeometry(part, edgeIndices) {
    const positions = [];
    for (const e of edgeIndices) {
      for (const v of [part.edges[2 * e], part.edges[2 * e + 1]]) {
        positions.push(part.vertices[3 * v], part.vertices[3 * v + 1], part.vertices[3 * v + 2]);
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    return geometry;
  }

  function pointsGeometry(part, vertexIndices) {
    const positions = [];
    for (const v of vertexIndices) {
      positions.push(part.vertices[3 * v], part.vertices[3 * v + 1], part.vertices[3 * v + 2]);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    return geometry;
  }

  function range(n) {
    return Array.from({ length: n }, (_, i) => i);
  }

  // Diagonal of the part's bounding box.
  function partSize(part) {
    const box = new THREE.Box3().setFromBufferAttribute(
      new THREE.Float32BufferAttribute(part.vertices, 3));
    return box.getSize(new THREE.Vector3()).length();
  }

  // One part: a group holding the face mesh, the edge lines, the vertex points and the
  // highlight of elements (a CF's PCs). `name` is "A" or "B".
  function buildPart(part, name, colour, opacity) {
    const group = new THREE.Group();
    group.name = name;
    const faceCount = part.faces.length;
    const edgeCount = part.edges.length / 2;
    const vertexCount = part.vertices.length / 3;
    const material = new THREE.MeshStandardMaterial({
      color: colour, roughness: 0.75, metalness: 0.0, flatShading: true,
      transparent: opacity < 1, opacity, polygonOffset: true, polygonOffsetFactor: 1,
      polygonOffsetUnits: 1,
    });
    const mesh = new THREE.Mesh(facesGeometry(part, range(faceCount)), material);
    mesh.name = name + '.faces';
    mesh.userData = { cfplanRole: 'part', part: name };
    const edges = new THREE.LineSegments(edgesGeometry(part, range(edgeCount)),
      new THREE.LineBasicMaterial({ color: 0x2a2f3a }));
    edges.name = name + '.edges';
    const points = new THREE.Points(pointsGeometry(part, range(vertexCount)),
      new THREE.PointsMaterial({ color: 0x2a2f3a, size: 3, sizeAttenuation: false }));
    points.name = name + '.vertices';
    const highlight = new THREE.Group();
    highlight.name = name + '.highlight';
    group.add(mesh, edges, points, highlight);
    const size = partSize(part);

    // Highlights the listed elements ({kind, index}); an empty list clears the highlight.
    function setHighlight(elements) {
      for (const child of [...highlight.children]) {
        highlight.remove(child);
        child.geometry.dispose();
      }
      const faces = elements.filter((e) => e.kind === 'face').map((e) => e.index);
      const edgeList = elements.filter((e) => e.kind === 'edge').map((e) => e.index);
      const vertexList = elements.filter((e) => e.kind === 'vertex').map((e) => e.index);
      if (faces.length) {
        const overlay = new THREE.Mesh(facesGeometry(part, faces), new THREE.MeshBasicMaterial({
          color: 0xffb000, transparent: true, opacity: 0.85, depthTest: true,
          side: THREE.DoubleSide }));
        overlay.userData = { cfplanRole: 'highlight' };
        overlay.renderOrder = 2;
        highlight.add(overlay);
      }
      if (edgeList.length) {
        const lines = new THREE.LineSegments(edgesGeometry(part, edgeList),
          new THREE.LineBasicMaterial({ color: 0xff3d00, depthTest: false }));
        lines.renderOrder = 3;
        highlight.add(lines);
      }
      if (vertexList.length) {
        const dots = new THREE.Points(pointsGeometry(part, vertexList),
          new THREE.PointsMaterial({ color: 0xff3d00, size: 9, sizeAttenuation: false,
            depthTest: false }));
        dots.renderOrder = 3;
        highlight.add(dots);
      }
    }

    return {
      name, data: part, group, mesh, edges, points, size, setHighlight,
      counts: { faces: faceCount, edges: edgeCount, vertices: vertexCount,
        triangles: mesh.geometry.attributes.position.count / 3 },
      highlightCount: () => highlight.children.length,
    };
  }

  // Ghosts of A at the sample poses: one InstancedMesh sharing A's face geometry.
  function buildGhosts(partA, poses) {
    // Fainter the more there are, so that a thousand overlapping ghosts do not saturate.
    const opacity = Math.max(0.04, Math.min(0.2, 2.5 / Math.sqrt(Math.max(1, poses.length))));
    const material = new THREE.MeshStandardMaterial({
      color: 0x3f86eb, transparent: true, opacity, depthWrite: false, flatShading: true });
    const ghosts = new THREE.InstancedMesh(partA.mesh.geometry, material, Math.max(1, poses.length));
    ghosts.count = poses.length;
    poses.forEach((pose, i) => ghosts.setMatrixAt(i, V.poseMatrix(pose)));
    ghosts.instanceMatrix.needsUpdate = true;
    ghosts.computeBoundingSphere();
    ghosts.name = 'A.samples';
    ghosts.userData = { cfplanRole: 'samples' };
    return ghosts;
  }

  V.buildPart = buildPart;
  V.buildGhosts = buildGhosts;
})(CfplanView);
