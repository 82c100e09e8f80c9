// Global setup of the browser tests: build the page once, serve dist/ on a free
// loopback port, and hand the address to the tests (inject('baseURL')).
import { build } from 'vite';
import { startStaticServer } from './static-server.js';

export default async function setup(project) {
  if (!process.env.E2E_SKIP_BUILD) {
    await build({ logLevel: 'warn' });
  }
  const server = await startStaticServer('dist');
  project.provide('baseURL', server.url);
  return () => server.close();
}
