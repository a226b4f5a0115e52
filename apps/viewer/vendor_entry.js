// Entry of the vendored bundle (vendor/cfplan_vendor.min.js, built by build_vendor.sh): the
// third-party code the viewer uses, exposed as the global `CfplanVendor`.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import cytoscape from 'cytoscape';

export { THREE, OrbitControls, GLTFLoader, cytoscape };
