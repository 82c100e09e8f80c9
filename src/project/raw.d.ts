// Vite's `?raw` imports: the file's text as a string (src/project/index.js).
declare module '*?raw' {
  const text: string;
  export default text;
}
