// cfplan view: the scene document (written by `cfplan view`, see apps/view_page.h) and the
// helpers every other file uses. Defines the namespace `CfplanView`; the third-party code is in
// `CfplanVendor` (three.js, OrbitControls, GLTFLoader, cytoscape.js).
'use strict';
var CfplanView = (function () {
  const THREE = CfplanVendor.THREE;
  const errors = [];

  // Every error (thrown, rejected, console.error) is kept for the test hook and shown.
  function reportError(message) {
    errors.push(String(message));
    const banner = document.getElementById('error-banner');
    if (banner) {
      banner.hidden = false;
      banner.textContent = 'error: ' + errors[errors.length - 1];
    }
  }
  window.addEventListener('error', (e) => reportError(e.message || e.error));
  window.addEventListener('unhandledrejection', (e) => reportError(e.reason));
  const consoleError = console.error.bind(console);
  console.error = function (...args) {
    reportError(args.join(' '));
    consoleError(...args);
  };

  function readScene() {
    const element = document.getElementById('cfplan-scene');
    return JSON.parse(element.textContent);
  }

  // [x, y, z, qw, qx, qy, qz] -> THREE.Matrix4 (pose of A in B).
  function poseMatrix(pose) {
    const q = new THREE.Quaternion(pose[4], pose[5], pose[6], pose[3]).normalize();
    const p = new THREE.Vector3(pose[0], pose[1], pose[2]);
    return new THREE.Matrix4().compose(p, q, new THREE.Vector3(1, 1, 1));
  }

  // THREE.Object3D's pose as [x, y, z, qw, qx, qy, qz] with qw >= 0 (cfplan's canonical sign).
  function objectPose(object) {
    const p = object.position;
    let q = object.quaternion;
    const s = q.w < 0 ? -1 : 1;
    return [p.x, p.y, p.z, s * q.w, s * q.x, s * q.y, s * q.z];
  }

  const kKinds = { v: 'vertex', e: 'edge', f: 'face' };

  // "A.v3-B.f1+A.e7-B.f1" -> [{text, a: {kind, index}, b: {kind, index}}, ...]; "" -> [].
  function parseCf(text) {
    if (!text) return [];
    return text.split('+').map((pcText) => {
      const m = /^A\.([vef])(\d+)-B\.([vef])(\d+)$/.exec(pcText.trim());
      if (!m) throw new Error('not a PC: ' + pcText);
      return {
        text: pcText,
        a: { kind: kKinds[m[1]], index: Number(m[2]) },
        b: { kind: kKinds[m[3]], index: Number(m[4]) },
      };
    });
  }

  // Short PC type of a parsed PC, e.g. "e-f".
  function pcType(pc) {
    return pc.a.kind[0] + '-' + pc.b.kind[0] + (pc.a.kind === 'edge' && pc.b.kind === 'edge' ? '-c' : '');
  }

  // "B.f3" for part "B", kind "face", index 3.
  function elementName(part, kind, index) {
    return part + '.' + kind[0] + index;
  }

  // Colour of a node by its dofs (0..6), a sequential palette from constrained to free.
  const kDofColours = ['#3b0f70', '#641a80', '#8c2981', '#de4968', '#fe9f6d', '#f9d057', '#c8e6a0'];
  function dofColour(dof) {
    return kDofColours[Math.max(0, Math.min(6, dof))];
  }

  return {
    THREE, errors, reportError, readScene, poseMatrix, objectPose, parseCf, pcType, elementName,
    dofColour,
  };
})();
