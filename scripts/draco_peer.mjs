// three.js GLTFLoader + DRACOLoader parse time of one .glb, in node, for side-by-side
// comparison with `sinew bench load` (scripts/bench_load.sh --draco). Uses the peers' pinned
// three.js (../shared/peers/run.sh installs it into $PEERS_DIR, default /tmp/sinew-peers) and
// three's own Draco decoder files (examples/jsm/libs/draco/gltf: Google's wasm build).
// DRACOLoader decodes in Web Workers, which node lacks: a Worker stand-in runs the worker's
// source (DRACOLoader builds it from its own DRACOWorker function) in this thread, fed the same
// messages, so what is timed is three's decoding itself without thread hand-offs.
// usage: node draco_peer.mjs FILE.glb [--runs N]
import { readFileSync } from 'node:fs';
import { resolveObjectURL } from 'node:buffer';

const peers = ( process.env.PEERS_DIR || '/tmp/sinew-peers' ) + '/threejs';
const three = peers + '/node_modules/three/examples/jsm';
const { GLTFLoader } = await import( three + '/loaders/GLTFLoader.js' );
const { DRACOLoader } = await import( three + '/loaders/DRACOLoader.js' );
const { readGltf, stripTextures, packGlb } = await import( peers + '/lib/gltf_io.mjs' );

globalThis.Worker = class {

	constructor( url ) {

		this.queue = [];
		resolveObjectURL( url ).text().then( ( body ) => {

			// The worker's global: typed array constructors are looked up on it by name.
			const self = Object.assign( Object.create( globalThis ), { location: { href: 'blob:worker' }, postMessage: ( data ) => queueMicrotask( () => this.onmessage( { data } ) ) } );
			// `process` and `importScripts` hidden so Emscripten's wrapper takes the worker path.
			const start = new Function( 'self', 'process', 'importScripts', 'var onmessage;\n' + body + '\nreturn onmessage;' );
			this.handler = start( self, undefined, () => {} );
			for ( const m of this.queue ) this.handler( { data: m } );

		} );

	}

	postMessage( m ) {

		if ( this.handler ) this.handler( { data: m } ); else this.queue.push( m );

	}

	terminate() {}

};

const dir = three + '/libs/draco/gltf/';
const draco = new DRACOLoader();
draco.setDecoderPath( dir );
draco.setWorkerLimit( 1 );
draco._loadLibrary = ( url, type ) => {

	const b = readFileSync( url );
	return Promise.resolve( type === 'text' ? b.toString( 'utf8' ) : b.buffer.slice( b.byteOffset, b.byteOffset + b.byteLength ) );

};
await draco.preload()._initDecoder();

const f = process.argv[ 2 ];
const runsAt = process.argv.indexOf( '--runs' );
const runs = runsAt > 0 ? Number( process.argv[ runsAt + 1 ] ) : 5;
const parse = () => {

	const file = readGltf( f );
	const data = packGlb( stripTextures( file.json ), file.bin );
	const loader = new GLTFLoader();
	loader.setDRACOLoader( draco );
	return new Promise( ( res, rej ) => loader.parse( data, '', res, rej ) );

};
await parse(); // warm-up: compiles the wasm decoder once, as a page would
const ms = [];
let tris = 0;
for ( let r = 0; r < runs; r ++ ) {

	const t0 = performance.now();
	const g = await parse();
	ms.push( performance.now() - t0 );
	tris = 0;
	g.scene.traverse( ( o ) => {

		if ( o.isMesh ) tris += ( o.geometry.index ? o.geometry.index.count : o.geometry.getAttribute( 'position' ).count ) / 3;

	} );

}
ms.sort( ( a, b ) => a - b );
console.log( JSON.stringify( { file: f, runs, ms_median: ms[ Math.floor( runs / 2 ) ], ms_min: ms[ 0 ], triangles: tris } ) );
process.exit( 0 );
