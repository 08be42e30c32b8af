// Google's own Draco decoder (npm draco3dgltf, the Emscripten build of the C++ library) on
// every KHR_draco_mesh_compression primitive of a .glb: the oracle tests/draco.rs compares
// sinew's decoding with. usage: node oracle.mjs FILE.glb > out.json
// Prints { primitives: [ { mesh, primitive, points, indices: [...], attributes: { SEMANTIC: [...] } } ] }
import { readFileSync } from 'node:fs';
import draco3d from 'draco3dgltf';

const data = readFileSync( process.argv[ 2 ] );
const dv = new DataView( data.buffer, data.byteOffset, data.byteLength );
const jsonLen = dv.getUint32( 12, true );
const json = JSON.parse( new TextDecoder().decode( data.subarray( 20, 20 + jsonLen ) ) );
const binStart = 20 + jsonLen + 8;
const bin = data.subarray( binStart, binStart + dv.getUint32( 20 + jsonLen, true ) );
const M = await draco3d.createDecoderModule( {} );
const out = [];
json.meshes.forEach( ( mesh, m ) => mesh.primitives.forEach( ( prim, p ) => {

	const ext = prim.extensions && prim.extensions.KHR_draco_mesh_compression;
	if ( ! ext ) return;
	const view = json.bufferViews[ ext.bufferView ];
	const bytes = bin.subarray( view.byteOffset || 0, ( view.byteOffset || 0 ) + view.byteLength );
	const decoder = new M.Decoder();
	const geo = new M.Mesh();
	const status = decoder.DecodeArrayToMesh( bytes, bytes.byteLength, geo );
	if ( ! status.ok() ) throw new Error( `mesh ${m} primitive ${p}: ${status.error_msg()}` );
	const faces = geo.num_faces();
	const ia = new M.DracoUInt32Array();
	const indices = [];
	for ( let f = 0; f < faces; f ++ ) {

		decoder.GetFaceFromMesh( geo, f, ia );
		indices.push( ia.GetValue( 0 ), ia.GetValue( 1 ), ia.GetValue( 2 ) );

	}
	const attributes = {};
	for ( const [ sem, id ] of Object.entries( ext.attributes ) ) {

		const att = decoder.GetAttributeByUniqueId( geo, id );
		const arr = new M.DracoFloat32Array();
		decoder.GetAttributeFloatForAllPoints( geo, att, arr );
		const n = geo.num_points() * att.num_components();
		const v = new Array( n );
		for ( let i = 0; i < n; i ++ ) v[ i ] = arr.GetValue( i );
		attributes[ sem ] = v;
		M.destroy( arr );

	}
	out.push( { mesh: m, primitive: p, points: geo.num_points(), indices, attributes } );
	M.destroy( ia ); M.destroy( geo ); M.destroy( decoder );

} ) );
console.log( JSON.stringify( { primitives: out } ) );
