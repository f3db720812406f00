// Writes a small glTF with one opaque and one BLEND material, using glTF-Transform.
import { Document, NodeIO } from '@gltf-transform/core';
const doc = new Document();
const buffer = doc.createBuffer();
function quad(name, z, size) {
  const p = new Float32Array([-size,-size,z, size,-size,z, size,size,z, -size,size,z]);
  const pos = doc.createAccessor().setType('VEC3').setArray(p).setBuffer(buffer);
  const idx = doc.createAccessor().setType('SCALAR').setArray(new Uint16Array([0,1,2,0,2,3])).setBuffer(buffer);
  return doc.createPrimitive().setAttribute('POSITION', pos).setIndices(idx);
}
const opaque = doc.createMaterial('wall').setBaseColorFactor([0.8,0.2,0.2,1]);
const glass = doc.createMaterial('glass').setBaseColorFactor([0.2,0.4,0.9,0.5]).setAlphaMode('BLEND');
const back = doc.createMesh('back').addPrimitive(quad('back', -1, 1.0).setMaterial(opaque));
const front = doc.createMesh('front').addPrimitive(quad('front', 0, 0.6).setMaterial(glass));
const scene = doc.createScene('scene');
scene.addChild(doc.createNode('back').setMesh(back));
scene.addChild(doc.createNode('front').setMesh(front).setTranslation([0.2, 0, 0]));
const cam = doc.createCamera('cam').setType('perspective').setYFov(0.8).setZNear(0.1).setZFar(100).setAspectRatio(4/3);
scene.addChild(doc.createNode('camera').setCamera(cam).setTranslation([0,0,4]));
await new NodeIO().write(process.argv[2], doc);
